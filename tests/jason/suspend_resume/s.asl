!count(1).
!control.
+!count(N) : N < 6 <- .print("count ", N); .wait(200); !count(N + 1).
+!count(_) <- .print("done counting").
+!control <- .wait(500); .suspend(count(_)); .print("suspended");
    .suspended(count(X), R); .print("suspended goal count(", X, ") reason ", R);
    .wait(300); .print("resuming"); .resume(count(_)); .wait(1500); .stopMAS.
