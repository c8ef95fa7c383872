{ include("doctor_base.asl") }
