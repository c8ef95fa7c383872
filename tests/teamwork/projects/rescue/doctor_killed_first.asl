crash_on(injured(1), killed).
{ include("doctor_base.asl") }
