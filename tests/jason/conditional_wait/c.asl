!waiter.
!setter.
+!waiter <- .wait(ready(X) & X > 2, 2000); ?ready(Y); .print("ready ", Y);
    .wait(never, 100, E); if (E >= 100) { .print("timed out after the limit") };
    .stopMAS.
+!setter <- -+ready(1); .wait(50); -+ready(2); .wait(50); -+ready(3).
