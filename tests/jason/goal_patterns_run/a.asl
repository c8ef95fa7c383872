// Jason's goal patterns in use: each goal is achieved, retried or dropped as its pattern says.
count(0).
n(0).

!start.

+!start
  <- !have(coffee); .print("after have: ", coffee);
     !have(coffee); .print("already had it");
     !thrice; .print("thrice done");
     !lit; .print("lit done");
     !j; .print("j done");
     -tidy; .wait(50); .print("tidy again? ", tidy);
     +req(1); +req(2); .wait(100);
     .findall(X, served(X), L); .print("served ", L);
     .stopMAS.
-!start[error(E)] <- .print("start failed: ", E); .stopMAS.

{ begin dg(have(X)) }
+!have(X) <- .print("making ", X); +have(X).
{ end }

{ begin bdg(thrice) }
+!thrice : count(N) & N < 3 <- -+count(N+1); .print("try ", N+1); .fail.
+!thrice : count(3) <- +thrice.
{ end }

{ begin ebdg(lit) }
+!lit <- .print("first way"); .fail.
+!lit <- .print("second way"); +lit.
{ end }

{ begin smc(j, dc) }
+!j <- ?n(N); -+n(N+1); .print("j try ", N); if (N >= 2) { +dc }.
{ end }
-!j <- .print("j failed, going on").

{ begin mg(tidy) }
+!tidy <- .print("tidying"); +tidy.
{ end }

{ begin sga("+req(X)", "true", serve(X)) }
{ end }
+!serve(X) <- .print("serving ", X); .wait(10); +served(X).
