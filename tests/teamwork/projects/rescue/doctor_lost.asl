crash_on(injured(1), lost).
{ include("doctor_base.asl") }
