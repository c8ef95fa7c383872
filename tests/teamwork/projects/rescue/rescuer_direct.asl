// Calls !form_team directly and handles its failure; a late proposal is then ignored.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
available_requirements([r1]).
formation_deadline(300).
real_time_floor(0).   // the deadline in mission time only: the slowpoke is late by 1200 mission ms
!start.
+!start <- !form_team(rescue, p); .print("unexpected team"); .stopMAS(0, 1).
-!start[error(no_team_cover), missing(M)] <-
    .print("no team: missing ", M);
    .wait(2500);
    .count(propose(_, _, _, _, _), N);
    .print("proposals kept after the deadline: ", N);
    .stopMAS(0, 3).
