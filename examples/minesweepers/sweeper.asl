// The sweeper has the task of clearing the minefield and a metal detector. It tries
// plan detonate first (nobody has explosive charges), then sweep with the others.
{ include("teamwork.asl") }
{ include("minefield_plans.asl") }
plans(clear_field, [detonate, sweep]).
available_requirements([metal_detector]).
formation_deadline(500).
team_policy(sweep, all).

!start.
+!start <-
    !check_requirements(clear_field);
    .send(arena, askOne, field(Armed, Disarmed, Removed), field(Armed, Disarmed, Removed));
    .print("field cleared: ", Removed, " mines removed, ", Armed, " armed, ", Disarmed, " disarmed left");
    .findall(M-W, outcome(clear_field, disarm, M, disarmed(W)), L);
    .sort(L, S);
    .print("disarmed by: ", S);
    .stopMAS.
-!start[error(task_impossible), reason(R)] <- .print("the field cannot be cleared: ", R); .stopMAS(0, 1).

// detect: the next mine the detector finds, or none when the field has no more.
+!perform(clear_field, detect, Mine, at(X, Y)) <-
    .my_name(Me);
    .send(arena, askOne, detect(Me, _M, X, Y), detect(_, Mine, X, Y));
    if (Mine \== none) { .print("detected ", Mine, " at (", X, ",", Y, ")") }
    else { .print("no more mines") }.
