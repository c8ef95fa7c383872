crash_on(injured(1), disconnected).
{ include("doctor_base.asl") }
