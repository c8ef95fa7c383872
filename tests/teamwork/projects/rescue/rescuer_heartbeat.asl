available_requirements([r1]).
team_policy(p, all).
heartbeat(200, 200).
{ include("rescuer_base.asl") }
