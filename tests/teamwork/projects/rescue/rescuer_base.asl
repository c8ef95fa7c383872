// The rescuer of a simulated rescue (no robots): finds the injured people of victims/1
// one by one (a1), discharges them after a doctor attended them (a3). The variants
// (rescuer_*.asl) add parameters before including this file.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
mission(rescue, p).
formation_deadline(D) :- deadline(D).
formation_deadline(300) :- not deadline(_).
victims([v(1, red), v(2, navy), v(3, green)]).
found_count(0).

!start.
+!start <-
    !check_requirements(rescue);
    .findall(I-W, outcome(rescue, a2, I, attended(W)), L);
    .sort(L, S);
    .print("mission accomplished: ", S);
    .stopMAS.
-!start[error(task_impossible), reason(R)] <- .print("mission impossible: ", R); .stopMAS(0, 3).
-!start[error(E)] <- .print("mission failed: ", E); .stopMAS(0, 4).

+!perform(rescue, a1, I, found(C)) : victims(Vs) & found_count(N) & .length(Vs, Len) & N < Len <-
    .wait(100);
    .nth(N, Vs, v(K, C));
    I = injured(K);
    -+found_count(N + 1);
    .print("found ", I, " (", C, ")").
+!perform(rescue, a1, none, _) <- .print("search over").
+!perform(rescue, a3, I, discharged) <- .wait(20); .print("discharged ", I).
+!task_ended(T, S) <- .print("ended hook: ", T, " ", S).
