// Knows plan p but has none of the missing requirements.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
available_requirements([r3]).
