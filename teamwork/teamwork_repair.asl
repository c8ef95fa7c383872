// teamwork_repair.asl: repair of a team that loses a member, and the heartbeat; part of
// teamwork.asl (included by it). docs/teamwork.md, "Repair".

// ================================================================ repair

// Ways a member is noticed lost: member_lost(A) added by the application or a bridge;
// its body down (body_down at the member itself); an explicit leave; a
// missed heartbeat; a message that cannot be delivered.
// member_lost(Me) at the agent itself: the others counted me lost (my host was cut off
// long enough, docs/distributed.md) and repaired without me: I leave every team I am a
// member of, as if dismissed (telling the initiator, should it not know); the tasks I
// initiated end as impossible (their members counted me lost: initiator_lost).
+member_lost(M) : .my_name(M) <-
    .findall(T, initiator(T, L) & L \== M & team(T, _, _) & not tw_left(T) & not tw_ended(T), Ts);
    for (.member(T, Ts)) {
        ?initiator(T, L);
        +tw_left(T);
        !tw_say(["counted lost by the team for ", T, ": leaving it"]);
        !!tw_drop_cycle(T);
        !tw_send_quietly(L, achieve, tw_leave(T, counted_lost))
    };
    .findall(T, tw_is_initiator(T) & not tw_ended(T), Is);
    for (.member(T, Is)) {
        .abolish(impossible_reason(T, _)); +impossible_reason(T, lost(M));
        !end_task(T, impossible)
    }.
+member_lost(M) <-
    .findall(T, tw_member(T, M) & not task_status(T, _), Ts);
    for (.member(T, Ts)) { !tw_lost(T, M, lost) }.

+!tw_lost(T, M, Why) : tw_is_initiator(T) <- !!tw_repair(T, M, Why).
+!tw_lost(T, M, Why) : initiator(T, M) & not task_status(T, _) <-
    !tw_say(["initiator ", M, " of ", T, " lost (", Why, ")"]);
    .abolish(impossible_reason(T, _)); +impossible_reason(T, initiator_lost(M));
    +task_status(T, impossible).
+!tw_lost(T, M, Why) : initiator(T, L) & not task_status(T, _) <-
    .send(L, achieve, tw_report_lost(T, M, Why)).
+!tw_lost(_, _, _).
-!tw_lost(_, _, _).

+!tw_report_lost(T, M, Why) <- !tw_lost(T, M, Why).
+!tw_leave(T, Why)[source(M)] <- !tw_lost(T, M, left(Why)).

// A link that comes back within link_grace(Ms) is no loss: the bridge resends the robot's
// commands after a reconnect, so the member goes on; still down after it, the member leaves.
// Whether it came back is what the wait says (met before its timeout), not the link's state
// afterwards: a link that flaps is down again by then, and that later drop has its own event
// and its own grace.
// The percepts are environment-neutral: body_down(Name, Why) when the agent's body (robot,
// link, simulator) is gone, body_up(Name) when it is back; the NXT bridge adds them beside
// its own nxt_disconnected / nxt_connected, any other environment may.
// An environment that stamps the percept with since(Ms), the mission time it saw the body
// go (the NXT bridge does), is believed over the agent's own timing: the member is lost only
// if that same outage is still on when the grace ends and began at least the grace before
// (.nano_time is the same mission clock). A busy agent may perceive a link that came back
// and dropped again as one change, with no body_up in between; the stamp tells them apart
// (issue 14: false losses under load).
+body_down(_, Why)[since(T0)] : tw_link_grace(G) & G > 0 <-
    .wait(body_up(_), G, _);
    !tw_confirm_lost(T0, G, Why).
+body_down(_, Why) : tw_link_grace(G) & G > 0 <-
    .wait(body_up(_), G, Waited);
    if (Waited >= G - 1 & not body_up(_) & body_down(_, _)) { !tw_link_lost(Why) }.
+body_down(_, Why) <-
    if (not body_up(_)) { !tw_link_lost(Why) }.
+!tw_confirm_lost(T0, G, Why) : body_down(_, _)[since(T0)] & not body_up(_) <-
    .nano_time(Ns);
    Down = Ns / 1000000 - T0;
    if (Down >= G) { !tw_link_lost(Why) } else { .wait(G - Down); !tw_confirm_lost(T0, G, Why) }.
+!tw_confirm_lost(_, _, _).
+!tw_link_lost(Why) <-
    .findall(T, initiator(T, _) & not task_status(T, _) & not tw_left(T), Ts);
    for (.member(T, Ts)) { !leave_team(T, body_down(Why)) }.
// Only a body still up counts: one that went down again before this plan ran (a robot's
// HELLO and a bad frame in one read) has a new body_down percept with its own grace check,
// which must not be removed here (the member would rejoin and never be declared lost). An
// environment removes its own percept when the body is back; only told ones go here.
+body_up(_) : body_up(_) <-
    for (body_down(R, W)[source(S)] & S \== percept) { -body_down(R, W)[source(S)] };
    .findall(T, tw_left(T) & initiator(T, _) & not task_status(T, _), Ts);
    for (.member(T, Ts)) { !rejoin_team(T) }.
+body_up(_).

// A member leaves (the initiator stays as coordinator but loses its requirements).
+!leave_team(T, Why) : tw_is_initiator(T) <- .my_name(Me); !!tw_repair(T, Me, Why).
+!leave_team(T, Why) : initiator(T, L) <-
    +tw_left(T);
    !tw_say(["leaving the team for ", T, " (", Why, ")"]);
    !!tw_drop_cycle(T);
    .send(L, achieve, tw_leave(T, Why)).
+!leave_team(_, _).
-!leave_team(_, _).

// The initiator counts me lost (say a bridge reported my robot gone): I stop working.
+!tw_dismissed(T, Why)[source(L)] : initiator(T, L) & not tw_left(T) <-
    +tw_left(T);
    !tw_say(["dismissed from the team for ", T, " (", Why, ")"]);
    !!tw_drop_cycle(T).
+!tw_dismissed(_, _).

// A member that left offers itself again to its initiator.
+!rejoin_team(T) : initiator(T, L) & team(T, P, _) <-
    ?tw_available(Av); ?tw_plan_reqs(P, Rs);
    .intersection(Av, Rs, O);
    !tw_say(["offering to rejoin the team for ", T, " with ", O]);
    .send(L, achieve, tw_rejoin(T, P, O)).
+!rejoin_team(_).

+!tw_rejoin(T, P, O)[source(M)] : team(T, P, _) & tw_is_initiator(T) & not tw_ended(T) <-
    !tw_lock_repair(T);
    ?team(T, P, Team);
    .findall([A, X], .member([A, X], Team) & A \== M, Rest);
    .abolish(lost(T, M, _));
    .concat(Rest, [[M, O]], New);
    !tw_say([M, " rejoins the team for ", T, " with ", O]);
    !tw_set_team(T, P, New);
    !tw_bring_up_to_date(T, [M]);
    !tw_send(T, M, achieve, execute_team_plan(T));
    .abolish(tw_repairing(T)).
+!tw_rejoin(_, _, _).

// The initiator repairs: the lost member's items return to the pool; still covered ->
// go on; else formation again for what is missing; no cover -> the task is impossible.
// A loss is often reported several ways at once (heartbeat, undeliverable message, the
// bridge): one repair at a time, and each checks under the lock that X is still a member.
+!tw_repair(T, X, _Why) : not tw_member(T, X) | task_status(T, _) | plan_failed(T, _) <- true.
+!tw_repair(T, X, Why) <-
    !tw_lock_repair(T);
    if (tw_member(T, X) & not task_status(T, _) & not plan_failed(T, _)) { !tw_do_repair(T, X, Why) };
    .abolish(tw_repairing(T)).
-!tw_repair(T, _X, _Why)[error(E)] <- .abolish(tw_repairing(T)); !tw_say(["repair failed: ", E]).

// Waiting for the lock and taking it are two steps, and another intention may take it in
// between: the taking is atomic and tried again until it succeeds.
+!tw_lock_repair(T) <-
    .wait(not tw_repairing(T));
    !tw_try_lock_repair(T, Got);
    if (Got == no) { !tw_lock_repair(T) }.
@tw_try_lock_repair[atomic]
+!tw_try_lock_repair(T, yes) : not tw_repairing(T) <- +tw_repairing(T).
+!tw_try_lock_repair(_, no).

+!tw_do_repair(T, X, Why) <-
    .my_name(Me);
    ?team(T, P, Team);
    !tw_say(["member ", X, " lost (", Why, ")"]);
    .abolish(lost(T, X, _)); +lost(T, X, Why);
    if (X \== Me) { !tw_send_quietly(X, achieve, tw_dismissed(T, Why)) };
    .findall([A, R], .member([A, R], Team) & A \== X, Rest);
    if (X == Me) { Kept = [[Me, []] | Rest] } else { Kept = Rest };
    !tw_set_team(T, P, Kept);
    .findall(c(A, I), claimed(T, A, I, X), Cs);
    // a synchronised joint item X was doing with others: they stop, every share returns
    .findall(j(A, I), .member(c(A, share(I, _)), Cs) & tw_going(T, A, I), Js);
    for (.member(c(A, I), Cs)) {
        .abolish(claimed(T, A, I, X)); .abolish(tw_claim_no(T, A, I, X, _)); .abolish(tw_taken(T, A, I, _, _));
        !tw_news(T, A, I, none);
        !tw_say([A, " on ", I, " returns to the pool"])
    };
    for (.member(j(A, I), Js)) { !tw_abort_joint(T, A, I, lost(X)) };
    .abolish(tw_misses(T, X, _));
    ?tw_plan_needs(P, Rs); ?tw_short(Rs, Kept, Missing);
    if (Missing == []) {
        !tw_say(["team for ", T, " still covers ", Rs, ": going on with ", Kept])
    } else {
        !tw_say(["team for ", T, " no longer covers ", Missing, ": forming again"]);
        .findall(A, .member([A, _], Kept) | lost(T, A, _), Exclude);
        !tw_recruit(T, P, Missing, Exclude, New);
        if (New = none(Still)) {
            !tw_say(["nobody can replace ", X, " for ", Still]);
            .abolish(impossible_reason(T, _)); +impossible_reason(T, uncovered(Still));
            !end_task(T, impossible)
        } else {
            .findall(A, .member([A, _], New), Newcomers);
            .concat(Kept, New, Team2);
            !tw_set_team(T, P, Team2);
            !tw_bring_up_to_date(T, Newcomers);
            !tw_say(["team for ", T, " repaired: ", Team2]);
            for (.member(A, Newcomers)) { !tw_send(T, A, achieve, execute_team_plan(T)) }
        }
    };
    !tw_check_end(T).

// What a newcomer must know: outcomes so far, claims, exhausted sources. Called after the
// team changed: whatever is informed from then on reaches the newcomer by the team, and
// what was informed before is in this snapshot (informing is atomic).
// The same snapshot goes to every member with each heartbeat: a lost or overtaken outcome,
// exhausted or claim message reaches them then (what they know already makes no event).
+!tw_bring_up_to_date(T, Ms) <-
    !tw_snapshot(T, All);
    for (.member(M, Ms)) { !tw_send(T, M, tell, All) }.
+!tw_snapshot(T, All) <-
    .findall(outcome(T, A, I, V), outcome(T, A, I, V), Os);
    .findall(tw_claim_news(T, A, I, S, W), claimed(T, A, I, W) & tw_news_seq(T, A, I, S), Cs0);
    .findall(tw_claim_news(T, A, I, S, none), tw_news_seq(T, A, I, S) & not claimed(T, A, I, _), Fs);
    .concat(Cs0, Fs, Cs);
    .findall(exhausted(T, A, W), exhausted(T, A, W), Es0);
    .findall(tw_exhausted_items(T, A, W, Is), tw_exhausted_items(T, A, W, Is), Xs);
    .concat(Es0, Xs, Es);
    .concat(Os, Cs, L1); .concat(L1, Es, All).

// ---- heartbeat: heartbeat(PeriodMs, TimeoutMs) at the initiator, default (1000, 3000);
// heartbeat(off) disables it

+!tw_heartbeat(T) : task_status(T, _) | plan_failed(T, _) <- true.
+!tw_heartbeat(T) : tw_heartbeat(Period, Timeout) <-
    .wait(Period);
    .my_name(Me);
    .findall(M, tw_member(T, M) & M \== Me, Ms);
    for (.member(M, Ms)) { !tw_ping(T, M, Timeout) };
    !tw_snapshot(T, All);
    .findall(M, tw_member(T, M) & M \== Me, Ms2);
    for (.member(M, Ms2)) { !tw_send_quietly(M, tell, All); !tw_send_quietly(M, achieve, tw_sync(T, All)) };
    !tw_heartbeat(T).
+!tw_heartbeat(_).
// At a member: what I produced and the initiator does not know yet (lost on the way) is
// told again; a member that never got execute_team_plan (lost) starts its cycle.
+!tw_sync(T, Known)[source(L)] : initiator(T, L) & not tw_left(T) <-
    .findall(outcome(T, A, I, V), outcome(T, A, I, V)[source(self)] & not .member(outcome(T, A, I, V), Known), Os);
    .my_name(Me);
    .findall(exhausted(T, A, Me), exhausted(T, A, Me)[source(self)] & not .member(exhausted(T, A, Me), Known), Es);
    .findall(tw_exhausted_items(T, A, Me, Is),
             tw_exhausted_items(T, A, Me, Is)[source(self)] & not .member(tw_exhausted_items(T, A, Me, Is), Known), Xs);
    .concat(Os, Es, M1); .concat(M1, Xs, Missing);
    if (Missing \== []) { !tw_send_quietly(L, tell, Missing) };
    if (not tw_cycling(T) & not tw_ended(T) & team(T, _, _)) { !!tw_member_run(T, L) }.
+!tw_sync(_, _).
// Lost after tw_heartbeat_misses silent (or negative: a team message may still be on its
// way to a newcomer) answers in a row.
+!tw_ping(T, _M, _Timeout) : task_status(T, _) | plan_failed(T, _) <- true.
+!tw_ping(T, M, Timeout) <-
    .send(M, askOne, tw_alive(T), Answer, Timeout);
    if (Answer == timeout | Answer == false) {
        if (tw_misses(T, M, K0)) { K = K0 + 1 } else { K = 1 };
        .abolish(tw_misses(T, M, _)); +tw_misses(T, M, K);
        ?tw_heartbeat_misses(Max);
        if (K >= Max & tw_member(T, M)) { !tw_lost(T, M, no_heartbeat) }
    } else { .abolish(tw_misses(T, M, _)) }.
-!tw_ping(T, M, _) <- !tw_lost(T, M, unreachable).
