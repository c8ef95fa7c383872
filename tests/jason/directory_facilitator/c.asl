!s.
+!s <- .wait(50); .df_subscribe(sell); .wait(400); .stopMAS.
+provider(A, S)[source(X)] <- .print("provider ", A, " ", S, " from ", X).
