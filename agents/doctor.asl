// A doctor robot (r2): drives to an injured person the rescuer found (a2) and attends
// them for a time given by the severity. One file for both doctors.
{ include("teamwork.asl") }
{ include("rescue_plans.asl") }

available_requirements([r2]).
teamwork_quiet.
care_ms(Sev, Ms) :- Ms = Sev * 8000.          // Red 24 s, Navy 16 s, Green 8 s

// My bid for a patient: how far my robot (its pose percept) is from them. The rescuer gives
// each patient to the free doctor with the lowest bid (claim_policy(cheapest)); no pose
// yet: bid 0, ties by name.
bid(rescue, a2, injured(K), D) :-
    pose(X0, Y0, _) & outcome(rescue, a1, injured(K), found(X, Y, _)) &
    D = math.sqrt((X - X0) * (X - X0) + (Y - Y0) * (Y - Y0)).

// The most severe patient first (the library's priority rule).
priority(rescue, a2, I, Sev) :- outcome(rescue, a1, I, found(_, _, C)) & severity(C, Sev).

+!perform(rescue, a2, injured(K), attended(Me, Ms)) <-
    .my_name(Me);
    if (not t0(_)) { .nano_time(T0); +t0(T0) };
    ?outcome(rescue, a1, injured(K), found(X, Y, C));
    ?severity(C, Sev);
    ?care_ms(Sev, Ms);
    .abolish(attending(_, _));
    +attending(injured(K), Sev);
    .print("ASSIGNED injured ", K, " (", C, ", severity ", Sev, "): driving to (", X, ",", Y, ")");
    goto(X, Y, K, C);
    .print("attending injured ", K, " for ", Ms / 1000, " s");
    attend(Ms);
    .abolish(attending(_, _)).

// Preemption: a more severe patient appears while I attend a less severe one, no other
// doctor is free, and no other doctor is busy with a less severe patient (ties: name
// order): I abandon mine (it returns to the pool for the next free doctor) and stop the robot.
doctor(M) :- team(rescue, _, Team) & .member([M, Rs], Team) & .member(r2, Rs).
busy_with(M, Sev) :- claimed(rescue, a2, I, M) & outcome(rescue, a1, I, found(_, _, C)) & severity(C, Sev).
free_doctor(Me) :- doctor(M) & M \== Me & not claimed(rescue, a2, _, M).
better_candidate(Me, Mine) :- doctor(M) & M \== Me & busy_with(M, S) & (S < Mine | (S == Mine & M < Me)).

+!outcome_received(rescue, a1, J, found(_, _, C)) :
        attending(I, Mine) & severity(C, New) & New > Mine & .my_name(Me) & I = injured(KI) & J = injured(KJ) &
        not claimed(rescue, a2, J, _) & not free_doctor(Me) & not better_candidate(Me, Mine) &
        initiator(rescue, L) <-
    .abolish(attending(_, _));
    .print("PREEMPT: leaving injured ", KI, " (severity ", Mine, ") for injured ", KJ, " (severity ", New, ")");
    .send(L, tell, preempted(Me, I, J));
    !abandon(rescue, a2, I);
    stop.
+!outcome_received(_, _, _, _).

+!task_ended(rescue, St) <- .print("told by the team: mission ", St, "; going home").
