// The plans each of Jason's goal-pattern directives makes of its block, as .list_plans
// shows them (the block's plans keep their file, the directive's have none).
b(10).
{ begin dg(g1) }
+!g1 : b(_) <- .print(a).
+!g1 <- .print(b).
{ end }
{ begin bdg(g2(X)) }
+!g2(X) <- .print(X).
{ end }
{ begin ebdg(g3) }
+!g3 : b(X) <- .print(X).
+!g3 <- .print(c).
{ end }
{ begin bc(g4) }
+!g4 <- .print(d).
{ end }
{ begin smc(g5, f5) }
+!g5 <- .print(e).
{ end }
{ begin rc(g6, m6) }
+!g6 <- .print(e).
{ end }
{ begin omc(g7, f7, m7) }
+!g7 <- .print(e).
{ end }
{ begin mg(g8) }
+!g8 <- .print(e).
{ end }
{ begin sga("+go(X,Y)", "(at(home) & not c)", at(X,Y)) }
{ end }
{ begin bc(at(X,Y), ebdg(at(X,Y))) }
+!at(X,Y) : b(X) <- go(X,Y).
+!at(X,Y) : not b(X) <- go(3,Y).
{ end }
{ begin dg(tower(T)) }
+!tower([T]) <- !on(T,table).
+!tower([X,Y|T]) <- !tower([Y|T]); !on(X,Y).
+!other <- true.
{ end }
+!z <- true.
!start.
+!start <- .list_plans; .findall(B, g8, L); .print(L); .relevant_plans({+!g4}, _, Labels); .print(Labels); .stopMAS.
