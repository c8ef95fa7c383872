// The initiator: finds the items (find), one per perform; optionally a member is lost
// (kill(Agent, AfterOutcomes) in the project's beliefs) to check repair and impossibility.
{ include("teamwork.asl") }
{ include("chain_plans.asl") }
mission(job, chain).
available_requirements([eye]).
items([1, 2, 3, 4]).
heartbeat(500, 1500).
team_policy(all).     // both fixers: they share the items, and one can be lost

!start.
+!start <- !check_requirements(job); .print("RESULT achieved"); .stopMAS.
-!start[error(task_impossible), reason(R)] <- .print("RESULT impossible ", R); .stopMAS(0, 3).
-!start[error(no_team_cover), missing(Rs)] <- .print("RESULT no_team ", Rs); .stopMAS(0, 4).
-!start[error(E)] <- .print("RESULT failed ", E); .stopMAS(0, 5).

+!perform(job, find, item(K), seen(K)) : items([K | Rest]) <- !work; -+items(Rest); .print("DID find item(", K, ")").
+!perform(job, find, none, _) : items([]).

+!outcome_received(job, A, I, _) <- .print("OUTCOME ", A, " ", I); !maybe_kill.
+!maybe_kill : kill(X, After) & .count(outcome(job, _, _, _)[source(_)], N) & N >= After & not killed(X) <-
    +killed(X); .print("KILL ", X); .kill_agent(X).
+!maybe_kill.
+lost(job, M, Why) <- .print("LOST ", M, " ", Why).
