crash_on(injured(1), blink).
{ include("doctor_base.asl") }
// Once back, the robot works normally.
+body_up(_) <- .abolish(crash_on(_, _)).
