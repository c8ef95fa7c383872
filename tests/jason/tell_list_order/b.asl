+!hi(N)[source(S)] <- .print("hi ", N, " from ", S).
+v(X)[source(S)] <- .print("v ", X, " from ", S); ?v(Y)[source(Z)]; .print("stored ", Y, " ", Z).
+w(X) <- .print("w ", X).
