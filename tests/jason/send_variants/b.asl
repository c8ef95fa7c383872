+hello[source(S)] <- .print("hello from ", S).
-hello[source(S)] <- .print("untold hello from ", S).
+everyone[source(S)] <- .print("broadcast from ", S).
+!work(N) <- .print("working ", N); .wait(1000); .print("work done").
-!work(N) <- .print("work failed").
