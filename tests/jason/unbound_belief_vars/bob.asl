// A belief with free variables is added as it is (Jason adds t(_, 1)).
!start.
+!start <-
   +t(X, 1);
   ?t(A, B);
   .print(B);
   +t(Y, 2)[note];
   .count(t(_, _), N);
   .print(N);
   if (t(Q, 2) & not .ground(Q)) { .print("still free") };
   -t(_, 1);
   .count(t(_, _), M);
   .print(M);
   .stopMAS.
+t(_, B) <- .print("added ", B).
