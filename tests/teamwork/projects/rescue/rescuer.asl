available_requirements([r1]).
{ include("rescuer_base.asl") }
