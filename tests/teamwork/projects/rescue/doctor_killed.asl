crash_on(injured(2), killed).
{ include("doctor_base.asl") }
