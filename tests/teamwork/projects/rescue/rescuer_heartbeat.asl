available_requirements([r1]).
team_policy(p, all).
heartbeat(200, 1000).   // a killed member is unreachable at the next ping; a live one has 1 s to answer
{ include("rescuer_base.asl") }
