crash_on(injured(1), blink).
{ include("doctor_base.asl") }
