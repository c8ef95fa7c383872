available_requirements([r1]).
team_policy(p, all).
{ include("rescuer_base.asl") }
