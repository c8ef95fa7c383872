// An initiator whose team is set up directly, then two repairs for the same loss started in
// the same step of the cycle.
{ include("teamwork.asl") }
plan(p, [a1]).
action(a1, [r2]).
heartbeat(off).

!go.
+!go <-
    .my_name(Me);
    +initiator(rescue, Me);
    +team(rescue, p, [[Me, []], [x, [r2]], [y, [r2]]]);
    !!tw_repair(rescue, x, first);
    !!tw_repair(rescue, x, second);
    .wait(not tw_repairing(rescue) & lost(rescue, x, _));
    .wait(100);
    ?team(rescue, p, Team);
    .print("team: ", Team);
    .stopMAS.
