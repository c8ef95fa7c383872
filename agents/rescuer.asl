// The rescuer robot (r1): has the rescue task, searches the table for injured people
// (a1), and discharges them after a doctor attended them (a3), telling the operator.
{ include("teamwork.asl") }
{ include("rescue_plans.asl") }

mission(rescue, p).
available_requirements([r1]).
team_policy(p, all).            // both doctors join: they share the patients
claim_policy(cheapest).         // each patient to the nearest free doctor (their bids)
formation_deadline(1000).
heartbeat(2000, 6000).          // generous: at --speed 20 one mission second is 50 ms
teamwork_quiet.                 // the library's own lines off: one line per event below

!start.

+!start <-
    .nano_time(T0); +t0(T0);
    .print("mission: find, attend and discharge every injured person on the table");
    .print("(times in [brackets] are mission seconds; lines starting with a date are teamd's log of the robot links)");
    !check_requirements(rescue);
    !summary;
    .stopMAS.
-!start[error(task_impossible), reason(R)] <-
    !summary;
    .print("MISSION IMPOSSIBLE: ", R);
    .stopMAS(0, 3).
-!start[error(no_team_cover), missing(Rs)] <-
    .print("MISSION IMPOSSIBLE: nobody offers ", Rs);
    .stopMAS(0, 3).
-!start[error(E)] <- .print("MISSION FAILED: ", E); .stopMAS(0, 4).

// ---------------------------------------------------------------- a1: search
// The tour runs in its own intention; each found(K, X, Y, Colour) percept the robot
// reports becomes one work item injured(K). A sheet already reported is never reported
// again (the robot keeps the percept; reported/1 guards it too).
unreported(K) :- found(K, _, _, _) & not reported(K).
// The tour's command completed (after the robot's SEARCH_END and its FOUND reports; with a
// flaky link its DONE may come only after a reconnect, and no command is left unfinished).
tour_over :- tour_done.

+!perform(rescue, a1, I, O) : not searching & not tour_over <-
    +searching;
    ?mission_seconds(S);
    .print("[", S, "s] search tour started");
    !!search;
    !perform(rescue, a1, I, O).
+!perform(rescue, a1, injured(K), found(X, Y, C)) : .findall(N, unreported(N), Ks) & Ks \== [] & .min(Ks, K) <-
    ?found(K, X, Y, C);
    +reported(K);
    ?severity(C, Sev);
    ?mission_seconds(S);
    +found_at(K, S);
    .print("[", S, "s] FOUND injured ", K, " at (", X, ",", Y, "), ", C, " sheet: severity ", Sev).
+!perform(rescue, a1, none, _) : tour_over & not unreported(_) <-
    ?mission_seconds(S);
    .print("[", S, "s] search over: nobody else on the table").
+!perform(rescue, a1, I, O) <-
    .wait(unreported(_) | tour_over, 5000, _);
    !perform(rescue, a1, I, O).

// The robot may still be connecting: wait for its link; a failed tour is tried again
// (at most 3 times); a tour that cannot run at all ends the search (tour_done by hand).
+!search <- !search(1).
+!search(_N) <-
    if (not nxt_connected(_)) { .wait(nxt_connected(_), 10000, _) };
    start_search;
    +tour_done.
-!search(N)[error(E)] : N < 3 <-
    .print("search tour failed (", E, "); trying again");
    .wait(1000);
    !search(N + 1).
-!search(_)[error(E)] <- .print("search tour failed (", E, "); giving up the search"); +tour_done.

// ---------------------------------------------------------------- a3: discharge
+!perform(rescue, a3, injured(K), discharged(S)) <-
    ?outcome(rescue, a2, injured(K), attended(D, _));
    remove_sheet(K);                    // the operator takes the sheet off the table
    ?mission_seconds(S);
    +discharged_at(K, S);
    .print("[", S, "s] DISCHARGED injured ", K, " (attended by ", D, "): operator, please take sheet ", K, " away").

// ---------------------------------------------------------------- events from the team
+!outcome_received(rescue, a2, injured(K), attended(D, Ms)) <-
    ?mission_seconds(S);
    +attended_at(K, S);
    .print("[", S, "s] ATTENDED injured ", K, " by ", D, " (", Ms / 1000, " s of care)").
+!outcome_received(_, _, _, _).

+preempted(D, injured(Old), injured(New))[source(D)] <-
    ?mission_seconds(S);
    +left_at(Old, D, New, S);
    .print("[", S, "s] PREEMPTED: ", D, " leaves injured ", Old, " for the more severe injured ", New,
           "; injured ", Old, " goes to the next free doctor").

+!team_changed(rescue, P, Team) <- .print("team for plan ", P, ": ", Team).
// The library noticed a member lost (its robot link down longer than link_grace, no
// heartbeat answer, ...): its patient goes back to the pool; the new team is printed next.
+lost(rescue, M, Why) <-
    ?mission_seconds(S);
    .print("[", S, "s] LOST ", M, " (", Why, "): whatever it was doing goes back to the pool").
+!task_ended(rescue, St) <- .print("task rescue ended: ", St, " (told to every member)").

// ---------------------------------------------------------------- the summary
// One line per patient (who found, who attended, who left them for whom, when), then totals.
+!summary <-
    ?mission_seconds(End);
    .print("================ rescue summary (times: mission seconds since the start) ================");
    .findall(K, reported(K), Ks0); .sort(Ks0, Ks);
    for (.member(K, Ks)) {
        ?found(K, X, Y, C);
        ?found_at(K, F);
        ?severity(C, Sev);
        if (outcome(rescue, a2, injured(K), attended(D, _)) & attended_at(K, A)) {
            .concat("attended by ", D, " until ", A, "s", Att)
        } else { Att = "not attended" };
        if (discharged_at(K, Dc)) { .concat("discharged ", Dc, "s", Dis) } else { Dis = "not discharged" };
        .findall(Txt, left_at(K, LD, LN, LS) & .concat(LD, " left them at ", LS, "s for injured ", LN, "; ", Txt), Ls);
        !joined(Ls, Left);
        .print("injured ", K, " (", C, ", severity ", Sev, ") at (", X, ",", Y, "): found ", F, "s; ", Left,
               Att, "; ", Dis)
    };
    .count(left_at(_, _, _, _), NP);
    .length(Ks, NF);
    .count(attended_at(_, _), NA);
    .count(discharged_at(_, _), ND);
    .print("preemptions: ", NP);
    .print("RESCUE SUMMARY: ", NF, " found, ", NA, " attended, ", ND, " discharged in ", End, " s of mission time").
+!joined([], "").
+!joined([S | Ss], R) <- !joined(Ss, R0); .concat(S, R0, R).
