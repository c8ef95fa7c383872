crash_on(injured(1), blink).
{ include("doctor_base.asl") }
// Once back, the robot works normally.
+nxt_connected(_) <- .abolish(crash_on(_, _)).
