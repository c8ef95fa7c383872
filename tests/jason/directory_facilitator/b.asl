!s.
+!s <- .df_subscribe(sell); .wait(100); .df_register(sell); .df_search(sell, L); .print(L); .df_search("sell", L2); .length(L2, N); .print(N).
+provider(A, S)[source(X)] <- .print("provider ", A, " ", S, " from ", X).
