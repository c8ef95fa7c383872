// The rescuer of a simulated rescue: finds the injured people in victims/1 one by one.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
mission(rescue, p).
available_requirements([r1]).
formation_deadline(300).
team_policy(p, all).
victims([v(1, red), v(2, navy), v(3, green)]).
found_count(0).

!start.
+!start <-
    !check_requirements(rescue);
    .findall(I-W, outcome(rescue, a2, I, attended(W)), L);
    .print("mission accomplished: ", L);
    .stopMAS.
-!start[error(E)] <- .print("mission failed: ", E); .stopMAS(0, 3).

+!perform(rescue, a1, I, found(C)) : victims(Vs) & found_count(N) & .length(Vs, Len) & N < Len <-
    .wait(100);
    .nth(N, Vs, v(K, C));
    I = injured(K);
    -+found_count(N + 1);
    .print("found ", I, " (", C, ")").
+!perform(rescue, a1, none, _) <- .print("search over").
+!perform(rescue, a3, I, discharged) <- .wait(20); .print("discharged ", I).
+!task_ended(T, S) <- .print("hook: ", T, " ", S).
