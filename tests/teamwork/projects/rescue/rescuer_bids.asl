// A rescuer that gives each patient to the free doctor with the lowest bid (claim_policy),
// finding them slowly enough that both doctors are free for each.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
mission(rescue, p).
available_requirements([r1]).
team_policy(p, all).
claim_policy(cheapest).
victims([1, 2, 3]).

!start.
+!start <-
    !check_requirements(rescue);
    .findall(I-W, outcome(rescue, a2, I, attended(W)), L);
    .sort(L, S);
    .print("mission accomplished: ", S);
    .stopMAS.
-!start[error(E)] <- .print("mission failed: ", E); .stopMAS(0, 4).
+!perform(rescue, a1, injured(K), found(K)) : victims([K | Rest]) <- .wait(3000); -+victims(Rest).
+!perform(rescue, a1, none, _) : victims([]).
+!perform(rescue, a3, _, discharged).
