!s.
+!s <- .df_register(sell); .df_register("buy", x); .wait(200); .df_deregister(buy); .df_search(buy, L); .print(L).
