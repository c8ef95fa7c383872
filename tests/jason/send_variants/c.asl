+hello[source(S)] <- .print("hello from ", S).
+everyone[source(S)] <- .print("broadcast from ", S).
