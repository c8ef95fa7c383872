!loop(0).
!stopper.
+!loop(N) <- .wait(40); !loop(N + 1).
-!loop(N) <- .print("loop failed at something").
+!stopper <- .wait(150);
    if (.desire(loop(_))) { .print("desires loop") }
    .drop_desire(loop(_));
    if (not .desire(loop(_))) { .print("loop dropped") }
    !!again;
    .wait(100);
    .drop_all_desires;
    .print("never printed").
+!again <- .print("again runs"); .wait(1000); .print("again ends").
