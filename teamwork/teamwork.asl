// teamwork.asl: multi-robot teamwork for teamd agents, after "A framework for
// multi-robotic teamwork" (chapters 2 and 3): recognition, cooperative solution, team
// formation by contract net, the plan execution cycle, termination; plus alternative
// plans and repair of a team that loses a member. docs/teamwork.md is the manual.
//
//   { include("teamwork.asl") }
//
// The programmer's interface is beliefs (mission/2, plans/2, plan/2, action/2,
// prerequisite/2, available_requirements/1 and a few parameters), goals
// (!check_requirements(T), !cooperate_to_solve(T), !form_team(T, P),
// !execute_team_plan(T), !end_task(T, S), !fail_plan(T), !abandon(T, A, I),
// !leave_team(T, Why), !rejoin_team(T)) and the hook +!perform(Task, Action, Item,
// Outcome) that the application writes. Names starting with tw_ are the library's own.

// ---------------------------------------------------------------- parameters

// Every timeout of the library is mission time (scaled by --speed) with a floor in real
// time, real_time_floor(Ms) (default 2000 real ms; tw_floor_ms/1 holds it in mission ms,
// set by !tw_init): at --speed 200 a 1000 ms deadline would be 5 ms of real time.
tw_real_floor(F) :- real_time_floor(F).
tw_real_floor(2000) :- not real_time_floor(_).
tw_at_least(Ms, E) :- tw_floor_ms(F) & E = math.max(Ms, F).
tw_at_least(Ms, Ms) :- not tw_floor_ms(_).
tw_deadline(D) :- formation_deadline(D0) & tw_at_least(D0, D).
tw_deadline(D) :- not formation_deadline(_) & tw_at_least(1000, D).
tw_policy(P, X) :- team_policy(P, X).
tw_policy(P, X) :- not team_policy(P, _) & team_policy(X).
tw_policy(P, minimal) :- not team_policy(P, _) & not team_policy(_).
tw_idle(Ms) :- idle_timeout(Ms).
tw_idle(2000) :- not idle_timeout(_).
// How long a request waits for its answer before it is asked again (3 times at most).
tw_answer_wait(W) :- tw_idle(I) & tw_at_least(I, W).
tw_max_attempts(N) :- max_attempts(N).
tw_max_attempts(3) :- not max_attempts(_).
tw_heartbeat(Period, Timeout) :- heartbeat(P0, T0) & tw_hb_floor(P0, T0, Period, Timeout).
tw_heartbeat(Period, Timeout) :- not heartbeat(_, _) & not heartbeat(off) & tw_hb_floor(1000, 3000, Period, Timeout).
tw_hb_floor(P0, T0, P, T) :- tw_floor_ms(F) & P = math.max(P0, F / 8) & T = math.max(T0, F).
tw_hb_floor(P, T, P, T) :- not tw_floor_ms(_).
// Consecutive heartbeats a member may miss before it counts as lost.
tw_heartbeat_misses(2).
tw_link_grace(Ms) :- link_grace(Ms).
tw_link_grace(0) :- not link_grace(_).
// Body or link down: the environment-neutral percept body_down(Name, Reason) (the NXT
// bridge adds it with its nxt_disconnected; any environment may): no volunteering.
tw_offline :- body_down(_, _).
// The volunteer's bid for a call (bid/3, the application's rule) and for an item (bid/4):
// a cost, lower is better, 0 when the application has none.
tw_bid(T, P, C) :- bid(T, P, C).
tw_bid(T, P, 0) :- not bid(T, P, _).
tw_item_bid(T, A, I, C) :- bid(T, A, I, C).
tw_item_bid(T, A, I, 0) :- not bid(T, A, I, _).

// ---------------------------------------------------------------- requirements

tw_as_list(X, X) :- .list(X).
tw_as_list(X, [X]) :- not .list(X).
tw_action_reqs(A, Rs) :- action(A, X) & tw_as_list(X, L) & .union(L, [], Rs).
tw_action_reqs(A, []) :- not action(A, _).
tw_plan_reqs(P, Rs) :-
    plan(P, As) &
    .findall(R, .member(A, As) & tw_action_reqs(A, L) & .member(R, L), L0) &
    .union(L0, [], Rs).
// Counts: count(Action, R, K) (the plan's data) asks for K distinct members providing R
// (two lifters for a heavy box). A need is R (one member) or count(R, K); the initiator
// counts as one when it has R. Recognition, formation (teamwork.cover) and repair count so.
tw_need_name(count(R, K), R) :- .number(K).
tw_need_name(R, R) :- not tw_counted_need(R).
tw_counted_need(count(_, K)) :- .number(K).
tw_need_count(count(_, K), K) :- .number(K).
tw_need_count(R, 1) :- not tw_counted_need(R).
tw_need(R, 1, R).
tw_need(R, K, count(R, K)) :- K > 1.
tw_names(Ns, Rs) :- .findall(R, .member(N, Ns) & tw_need_name(N, R), Rs).
tw_plan_count(P, R, K) :- plan(P, As) & .findall(C, .member(A, As) & count(A, R, C) & .number(C), Cs) & .max([1 | Cs], K).
tw_plan_needs(P, Ns) :- tw_plan_reqs(P, Rs) & .findall(N, .member(R, Rs) & tw_plan_count(P, R, K) & tw_need(R, K, N), Ns).
tw_max_need(L, R, K) :- .findall(C, .member(N, L) & tw_need_name(N, R) & tw_need_count(N, C), Cs) & .max(Cs, K).
tw_have(R, Av, 1) :- .member(R, Av).
tw_have(R, Av, 0) :- not .member(R, Av).
// What a team ([[Agent, Provides], ...]) still lacks of the needs Ns.
tw_team_count(Team, R, H) :- .findall(A, .member([A, Rs], Team) & .member(R, Rs), L) & .length(L, H).
tw_short(Ns, Team, Short) :-
    .findall(E, .member(N, Ns) & tw_need_name(N, R) & tw_need_count(N, K) & tw_team_count(Team, R, H) &
                H < K & D = K - H & tw_need(R, D, E), Short).
tw_available(Av) :- available_requirements(X) & tw_as_list(X, L) & .union(L, [], Av).
tw_available([]) :- not available_requirements(_).
// The plans of a task, in the order they are tried.
tw_task_plans(T, Ps) :- plans(T, Ps).
tw_task_plans(T, Ps) :- not plans(T, _) & .findall(P, mission(T, P), Ps).

// ---------------------------------------------------------------- team views

tw_is_initiator(T) :- initiator(T, L) & .my_name(L).
tw_member(T, M) :- team(T, _, Team) & .member([M, _], Team).
tw_provides(T, M, Rs) :- team(T, _, Team) & .member([M, Rs], Team).
tw_can(T, M, A) :- tw_provides(T, M, Rs) & tw_action_reqs(A, Req) & .difference(Req, Rs, []).
tw_covered(Team, Cov) :- .findall(R, .member([_, Rs], Team) & .member(R, Rs), L) & .union(L, [], Cov).
tw_source(A) :- not prerequisite(A, _).
tw_ended(T) :- task_status(T, _) | plan_failed(T, _) | tw_left(T).
tw_all_joined(T, P, Team) :-
    .my_name(Me) & not (.member([M, _], Team) & M \== Me & not tw_joined(T, P)[source(M)]).
// Answered to the initiator's heartbeat (askOne).
tw_alive(T) :- team(T, _, _) & not tw_left(T).

// ---------------------------------------------------------------- choosing an action

tw_prio(T, A, I, P) :- priority(T, A, I, P).
tw_prio(T, A, I, 0) :- not priority(T, A, I, _).
// A member performs several actions at once (one lane per action: the rescuer discharges
// while its search goes on), but never two performs of one action, nor two actions that
// share a requirement declared exclusive(R) (one robot's wheels, say).
tw_free(T, A) :- not tw_running(T, A, _) & not tw_conflict(T, A).
tw_conflict(T, A) :-
    tw_running(T, B, _) & exclusive(R) &
    tw_action_reqs(A, Ra) & .member(R, Ra) & tw_action_reqs(B, Rb) & .member(R, Rb).
// c(-Priority, Kind, -PlanPosition, Item, Action): work on known items (Kind 0) before
// producing new ones (Kind 1), later actions of the plan first, items in term order.
tw_candidate(T, c(NP, 0, NIdx, I, A)) :-
    .my_name(Me) & team(T, P, _) & plan(P, As) & .nth(Idx, As, A) &
    prerequisite(A, Pre1) & not tw_joint(A, _) & tw_can(T, Me, A) & tw_free(T, A) &
    outcome(T, Pre1, I, _) & not outcome(T, A, I, _) & not claimed(T, A, I, _) &
    not (prerequisite(A, Pre) & not outcome(T, Pre, I, _)) &
    tw_prio(T, A, I, Pr) & NP = -Pr & NIdx = -Idx.
// A joint action (count(A, R, K), K > 1): each item is done by K distinct members, one
// share(Item, J) each (J = 1..K), claimed like an item; a member takes one share of an item.
tw_candidate(T, c(NP, 0, NIdx, share(I, J), A)) :-
    .my_name(Me) & team(T, P, _) & plan(P, As) & .nth(Idx, As, A) &
    tw_joint(A, K) & prerequisite(A, Pre1) & tw_can(T, Me, A) & tw_free(T, A) &
    outcome(T, Pre1, I, _) & not outcome(T, A, I, _) &
    not (prerequisite(A, Pre) & not outcome(T, Pre, I, _)) &
    not tw_my_share(T, A, I, Me) & tw_gather_ok(T, A, I) &
    .range(J, 1, K) & not claimed(T, A, share(I, J), _) & not outcome(T, A, share(I, J), _) &
    tw_prio(T, A, I, Pr) & NP = -Pr & NIdx = -Idx.
tw_candidate(T, c(NP, 1, NIdx, new, A)) :-
    .my_name(Me) & team(T, P, _) & plan(P, As) & .nth(Idx, As, A) &
    tw_source(A) & tw_can(T, Me, A) & not exhausted(T, A, Me) & tw_free(T, A) &
    tw_prio(T, A, new, Pr) & NP = -Pr & NIdx = -Idx.
tw_joint(A, K) :- .findall(C, count(A, _, C) & .number(C), Cs) & Cs \== [] & .max(Cs, K) & K > 1.
tw_my_share(T, A, I, M) :- claimed(T, A, share(I, _), M) | outcome(T, A, share(I, _), by(M, _)).
tw_choice(T, A, I) :- .findall(C, tw_candidate(T, C), L) & L \== [] & .sort(L, [c(_, _, _, I, A) | _]).

// Every source action exhausted by someone and by every member able to do it, and every
// item through every action that is not a source.
tw_all_done(T) :-
    team(T, P, Team) & plan(P, As) &
    not (.member(A, As) & tw_source(A) & not exhausted(T, A, _)) &
    not (.member(A, As) & tw_source(A) & .member([M, _], Team) & tw_can(T, M, A) & not exhausted(T, A, M)) &
    not (outcome(T, S, I, _) & tw_source(S) & .member(A, As) & not tw_source(A) & not outcome(T, A, I, _)) &
    not (exhausted(T, S, M) & not tw_exhausted_items(T, S, M, _)) &
    not (tw_exhausted_items(T, S, M, Is) & .member(I, Is) & not outcome(T, S, I, _)).

// ---------------------------------------------------------------- helpers

+!tw_say(_) : teamwork_quiet.
+!tw_say(Parts) <- !tw_text(Parts, "", S); .print("teamwork: ", S).
+!tw_text([], S, S).
+!tw_text([P | Ps], Acc, S) <-
    if (.string(P)) { X = P } else { .term2string(P, X) };
    .concat(Acc, X, Acc2);
    !tw_text(Ps, Acc2, S).

+!tw_next_round(R) : tw_round_counter(N) <- -tw_round_counter(N); R = N + 1; +tw_round_counter(R).
+!tw_next_round(R) <- R = 1; +tw_round_counter(1).

// C++ actions when teamd registered them (register_teamwork_actions), else AgentSpeak.
// Which: a probe that cannot fail when they are registered (teamwork.missing of empty
// lists), once per agent; then the real-time floor in mission ms (teamwork.mission_ms
// knows the clock's speed; without it the speed is taken as 1).
+!tw_init : tw_impl(_) <- true.
+!tw_init <-
    !tw_probe;
    ?tw_real_floor(F);
    if (tw_impl(cpp)) { teamwork.mission_ms(F, Ms) } else { Ms = F };
    .abolish(tw_floor_ms(_)); +tw_floor_ms(Ms).
+!tw_probe <- teamwork.missing([], [], []); +tw_impl(cpp).
-!tw_probe <- +tw_impl(asl).

+!tw_missing(R, A, M) : tw_impl(cpp) <- teamwork.missing(R, A, M).
+!tw_missing(R, A, M) <-
    ?tw_names(R, Ns0); .union(Ns0, [], Ns);
    .findall(E, .member(X, Ns) & tw_max_need(R, X, K) & tw_have(X, A, H) & H < K & D = K - H & tw_need(X, D, E), M).

// Team = [[Agent, Assigned], ...], or none when the offers cannot cover Missing.
+!tw_cover(M, Offers, Pol, Team) : tw_impl(cpp) <-
    if (teamwork.cover(M, Offers, T0, Pol)) { Team = T0 } else { Team = none }.
+!tw_cover(M, Offers, Pol, Team) <- !tw_cover_asl(M, Offers, Pol, Team).

// The AgentSpeak cover (the same results as teamwork.cover).
{ include("teamwork_cover.asl") }

// Messages to the other members; an unreachable member is reported lost.
+!tw_tell_team(T, C) <- !tw_send_team(T, tell, C).
+!tw_untell_team(T, C) <- !tw_send_team(T, untell, C).
+!tw_send_team(T, Perf, C) <-
    .my_name(Me);
    .findall(M, tw_member(T, M) & M \== Me, Ms);
    for (.member(M, Ms)) { !tw_send(T, M, Perf, C) }.
+!tw_send(_T, M, Perf, C) <- .send(M, Perf, C).
-!tw_send(T, M, _Perf, _C) <- !tw_lost(T, M, unreachable).
+!tw_send_quietly(M, Perf, C) <- .send(M, Perf, C).
-!tw_send_quietly(_, _, _).

// Optional hooks, called (as new intentions) only when the application has a plan for
// them; a hook with no applicable plan for these arguments is skipped quietly.
+!tw_hook(task_ended(T, S)) : .relevant_plans({+!task_ended(_, _)}, L) & L \== [] <-
    !!tw_run_hook(task_ended(T, S)).
+!tw_hook(outcome_received(T, A, I, V)) : .relevant_plans({+!outcome_received(_, _, _, _)}, L) & L \== [] <-
    !!tw_run_hook(outcome_received(T, A, I, V)).
+!tw_hook(team_changed(T, P, Team)) : .relevant_plans({+!team_changed(_, _, _)}, L) & L \== [] <-
    !!tw_run_hook(team_changed(T, P, Team)).
+!tw_hook(_).
+!tw_run_hook(G) <- !G.
-!tw_run_hook(_)[error(no_applicable)].
-!tw_run_hook(_)[error(no_relevant)].
-!tw_run_hook(G)[error(E)] <- !tw_say(["hook ", G, " failed: ", E]).

+!tw_note_requirements(T, P, Rs, M) <-
    .abolish(requirements(T, _, _)); +requirements(T, P, Rs);
    .abolish(missing_requirements(T, _, _)); +missing_requirements(T, P, M).

+!tw_cleanup(T) <-
    .abolish(outcome(T, _, _, _)); .abolish(claimed(T, _, _, _)); .abolish(exhausted(T, _, _));
    .abolish(plan_failed(T, _)); .abolish(task_status(T, _)); .abolish(tw_stopped(T));
    .abolish(tw_grant(T, _, _, _, _)); .abolish(tw_failures(T, _, _, _)); .abolish(team(T, _, _));
    .abolish(initiator(T, _)); .abolish(lost(T, _, _)); .abolish(tw_left(T));
    .abolish(impossible_reason(T, _)); .abolish(tw_joined(T, _)); .abolish(tw_repairing(T));
    .abolish(tw_end_ack(T)); .abolish(tw_running(T, _, _)); .abolish(tw_cycling(T));
    .abolish(tw_claiming(T, _, _, _)); .abolish(tw_holding(T, _, _, _)); .abolish(tw_claim_no(T, _, _, _, _));
    .abolish(tw_taken(T, _, _, _, _)); .abolish(tw_news_seq(T, _, _, _)); .abolish(tw_team_v(T, _, _));
    .abolish(tw_misses(T, _, _)); .abolish(tw_bids(T, _, _, _)); .abolish(tw_seen(T, _, _, _, _));
    .abolish(tw_exhausted_items(T, _, _, _)); .abolish(tw_team_sent(T, _)); .abolish(tw_item_watch(T, _, _));
    .abolish(tw_going(T, _, _)); .abolish(tw_ready_got(T, _, _, _, _)); .abolish(tw_share_result(T, _, _, _, _));
    .abolish(tw_go(T, _, _, _, _)); .abolish(tw_go_at(T, _, _, _)); .abolish(tw_joint_aborted(T, _, _, _)); .abolish(tw_performing(T, _, _, _)).

// ================================================================ 1. recognition

+!check_requirements(T) : tw_task_plans(T, [P | _]) <-
    !tw_init;
    !tw_start_deadline(T);
    ?tw_plan_needs(P, Rs); ?tw_available(Av);
    !tw_missing(Rs, Av, M);
    !tw_note_requirements(T, P, Rs, M);
    !tw_say(["recognition: ", T, " with plan ", P, " requires ", Rs, ", missing ", M]);
    if (M == []) { !perform_alone(T, P) } else { !cooperate_to_solve(T) }.
+!check_requirements(T) <-
    !tw_say(["no mission for ", T]);
    .fail(error(no_plan), task(T)).

// A team of one: no call for proposals.
+!perform_alone(T, P) <-
    !tw_say(["performing ", T, " alone with plan ", P]);
    !tw_cleanup(T);
    !form_team(T, P);
    !execute_team_plan(T).

// ================================================================ 2. cooperative solution

// The task's plans in turn: no cover by the deadline, or the plan failed -> the next one.
+!cooperate_to_solve(T) : tw_task_plans(T, Ps) & Ps \== [] <- !tw_try_plans(T, Ps, []).
+!cooperate_to_solve(T) <- !tw_say(["no plan for ", T]); .fail(error(no_plan), task(T)).

// Tried = [Plan-Result, ...] of the plans already tried, latest first.
+!tw_try_plans(T, [], Tried) <-
    !tw_say(["no plan left for ", T, ": the task is impossible"]);
    .abolish(impossible_reason(T, _)); +impossible_reason(T, no_plan_left(Tried));
    +task_status(T, impossible);
    .fail(error(task_impossible), task(T), reason(no_plan_left(Tried))).
+!tw_try_plans(T, [_P | _Ps], _Tried) : tw_deadline_passed(T) <-
    .abolish(impossible_reason(T, _)); +impossible_reason(T, deadline);
    +task_status(T, impossible);
    .fail(error(task_impossible), task(T), reason(deadline)).
+!tw_try_plans(T, [P | Ps], Tried) <-
    .abolish(tw_result(T, P, _));
    !tw_attempt(T, P);
    ?tw_result(T, P, R);
    if (R == done) {
        true
    } elif (R == impossible) {
        ?impossible_reason(T, Why);
        .fail(error(task_impossible), task(T), reason(Why))
    } else {
        if (Ps \== []) { !tw_say(["plan ", P, " for ", T, " did not work (", R, "): trying the next plan"]) };
        !tw_try_plans(T, Ps, [P-R | Tried])
    }.

+!tw_attempt(T, P) <-
    !tw_cleanup(T);
    !form_team(T, P);
    !execute_team_plan(T);
    +tw_result(T, P, done).
-!tw_attempt(T, P)[error(no_team_cover), missing(M)] <- +tw_result(T, P, no_team_cover(M)).
-!tw_attempt(T, P)[error(plan_failed)] <- +tw_result(T, P, plan_failed).
-!tw_attempt(T, P)[error(task_impossible)] <- +tw_result(T, P, impossible).
-!tw_attempt(T, P)[error(E)] <- !tw_say(["plan ", P, " for ", T, " failed: ", E]); +tw_result(T, P, error(E)).

// A task deadline (task_deadline(T, Ms), mission ms from !check_requirements): when it
// passes, a running team is told impossible (reason deadline); during formation the
// next plan is not tried.
+!tw_start_deadline(T) : task_deadline(T, D) <- .abolish(tw_deadline_passed(T)); !!tw_watch_deadline(T, D).
+!tw_start_deadline(_).
+!tw_watch_deadline(T, D) <-
    .wait(D);
    if (not task_status(T, achieved) & not task_status(T, irrelevant) & not task_status(T, impossible)) {
        +tw_deadline_passed(T);
        if (tw_is_initiator(T) & team(T, _, _) & not task_status(T, _) & not plan_failed(T, _)) {
            !tw_say(["task ", T, " passed its deadline (", D, " ms)"]);
            .abolish(impossible_reason(T, _)); +impossible_reason(T, deadline);
            !end_task(T, impossible)
        }
    }.

// ================================================================ 3. team formation

// Contract net: call for proposals with the missing requirements; after the deadline a
// cover of them among the volunteers; the team told to every member, who confirm.
+!form_team(T, P) <-
    !tw_init;
    .my_name(Me);
    ?tw_plan_needs(P, Rs); ?tw_available(Av);
    !tw_missing(Rs, Av, M);
    ?tw_names(Rs, Names); .intersection(Names, Av, Mine);
    !tw_note_requirements(T, P, Rs, M);
    if (M == []) { New = [] } else { !tw_recruit(T, P, M, [Me], New) };
    if (New = none(Still)) {
        !tw_say(["no team covers ", M, " for ", T, " with plan ", P, " by the deadline; the offers lack ", Still]);
        .fail(error(no_team_cover), missing(Still), task(T), plan(P))
    };
    .abolish(team(T, _, _)); .abolish(initiator(T, _)); .abolish(tw_joined(T, _));
    +initiator(T, Me);
    !tw_set_team(T, P, [[Me, Mine] | New]);
    ?tw_deadline(D);
    .wait(tw_all_joined(T, P, [[Me, Mine] | New]), D, _);
    // A member silent so far is asked once more (its confirmation may have been lost).
    .findall(A, .member([A, _], New) & not tw_joined(T, P)[source(A)], Silent0);
    if (Silent0 \== []) {
        ?tw_team_sent(T, Msg);
        for (.member(A, Silent0)) { !tw_send_quietly(A, tell, Msg) };
        .wait(tw_all_joined(T, P, [[Me, Mine] | New]), D, _)
    };
    .findall(A, .member([A, _], New) & not tw_joined(T, P)[source(A)], Silent);
    if (Silent \== []) {
        !tw_say(["no confirmation from ", Silent, ": they are left out"]);
        .findall([A, X], .member([A, X], [[Me, Mine] | New]) & not .member(A, Silent), Kept);
        ?tw_short(Rs, Kept, Uncovered);
        if (Uncovered \== []) {
            !tw_set_team(T, P, [[Me, Mine]]);
            .fail(error(no_team_cover), missing(Uncovered), task(T), plan(P))
        };
        !tw_set_team(T, P, Kept)
    };
    ?team(T, P, Team);
    !tw_say(["team for ", T, " with plan ", P, ": ", Team]).

// New = [[Agent, Assigned], ...] covering Missing, or none(NobodyOffered). Every agent
// answers a call (propose or refuse): formation goes on as soon as all have answered; the
// deadline only bounds the silence of those that do not.
tw_proposal(T, P, A, O, R, 0) :- propose(T, P, A, O, R)[source(A)].
tw_proposal(T, P, A, O, R, C) :- propose(T, P, A, O, R, C)[source(A)].
tw_answered(R, N) :- propose(_, _, N, _, R)[source(N)] | propose(_, _, N, _, R, _)[source(N)] | refuse(_, _, N, R)[source(N)].
tw_all_answered(R) :- .my_name(Me) & .all_names(Ns) & not (.member(N, Ns) & N \== Me & not tw_answered(R, N)).
+!tw_recruit(T, P, Missing, Exclude, New) <-
    !tw_next_round(Round);
    !tw_say(["call for proposals for ", T, " with plan ", P, ": missing ", Missing]);
    +tw_open(Round);
    .broadcast(tell, cfp(T, P, Missing, Round));
    ?tw_deadline(D);
    // Halfway, the agents still silent are called again (a call may have been lost).
    .wait(tw_all_answered(Round), D / 2, _);
    if (not tw_all_answered(Round)) {
        .my_name(Me); .all_names(Ns);
        .findall(N, .member(N, Ns) & N \== Me & not tw_answered(Round, N), Silent);
        for (.member(N, Silent)) { !tw_send_quietly(N, tell, cfp(T, P, Missing, Round)) };
        .wait(tw_all_answered(Round), D / 2, _)
    };
    -tw_open(Round);
    .findall([A, O, C], tw_proposal(T, P, A, O, Round, C) & not .member(A, Exclude), Offers);
    .abolish(propose(_, _, _, _, Round)); .abolish(propose(_, _, _, _, Round, _)); .abolish(refuse(_, _, _, Round));
    ?tw_policy(P, Pol);
    !tw_cover(Missing, Offers, Pol, Cover);
    if (Cover == none) {
        .findall([A, O], .member([A, O, _], Offers), Got);
        ?tw_short(Missing, Got, Still);
        New = none(Still)
    } else {
        New = Cover
    }.

// A late or foreign answer is dropped.
+propose(T, P, A, O, Round)[source(_S)] : not tw_open(Round) <- .abolish(propose(T, P, A, O, Round)).
+propose(_, _, _, _, _).
+propose(T, P, A, O, Round, C)[source(_S)] : not tw_open(Round) <- .abolish(propose(T, P, A, O, Round, C)).
+propose(_, _, _, _, _, _).
+refuse(T, P, A, Round)[source(_S)] : not tw_open(Round) <- .abolish(refuse(T, P, A, Round)).
+refuse(_, _, _, _).

// Volunteering: I know the plan and have some of what is missing; the proposal carries my
// bid (bid/3). Otherwise I refuse, so that the initiator need not wait for me.
+cfp(T, P, Missing, Round)[source(L)] :
        plan(P, _) & tw_available(Av) & tw_names(Missing, Ns) & .intersection(Ns, Av, O) & O \== [] &
        .my_name(Me) & L \== Me & not tw_offline & not tw_left(T) &
        not (initiator(T, L) & tw_member(T, Me) & not tw_ended(T)) <-
    .abolish(cfp(T, P, Missing, Round));
    !tw_init;
    ?tw_bid(T, P, Cost);
    !tw_say(["volunteering for ", T, " (plan ", P, ", asked by ", L, ") with ", O]);
    .send(L, tell, propose(T, P, Me, O, Round, Cost)).
+cfp(T, P, Missing, Round)[source(L)] <-
    .abolish(cfp(T, P, Missing, Round));
    .my_name(Me);
    if (L \== Me) { !tw_send_quietly(L, tell, refuse(T, P, Me, Round)) }.

// The team is told with a version (the initiator's counter, never reset): a member keeps
// the latest, so a team message overtaken by an older one does not undo a repair.
+!tw_set_team(T, P, Team) <-
    .abolish(team(T, _, _));
    +team(T, P, Team);
    !tw_next_team_version(V);
    .abolish(tw_team_sent(T, _)); +tw_team_sent(T, tw_team(T, P, Team, V));
    !tw_tell_team(T, tw_team(T, P, Team, V));
    !tw_hook(team_changed(T, P, Team)).
+!tw_next_team_version(V) : tw_team_counter(N) <- -tw_team_counter(N); V = N + 1; +tw_team_counter(V).
+!tw_next_team_version(1) <- +tw_team_counter(1).

// A member learns its team (first time or after a repair).
+tw_team(T, P, Team, V)[source(L)] <-
    .abolish(tw_team(T, P, Team, V));
    !tw_init;
    !tw_take_team(T, P, Team, V, L).
@tw_take_team_old[atomic]
+!tw_take_team(T, P, _Team, V, L) : tw_team_v(T, L, V0) & V0 >= V <- .send(L, tell, tw_joined(T, P)).
@tw_take_team[atomic]
+!tw_take_team(T, P, Team, V, L) <-
    .abolish(tw_team_v(T, _, _)); +tw_team_v(T, L, V);
    .abolish(team(T, _, _)); +team(T, P, Team);
    .abolish(initiator(T, _)); +initiator(T, L);
    .abolish(tw_left(T));
    .send(L, tell, tw_joined(T, P));
    !tw_hook(team_changed(T, P, Team)).
+team(_, _, _).


// ================================================================ 4. plan execution cycle

+!execute_team_plan(T) : tw_is_initiator(T) & team(T, P, Team) <-
    .abolish(task_status(T, _)); .abolish(plan_failed(T, _)); .abolish(tw_stopped(T));
    !tw_say(["executing plan ", P, " for ", T]);
    .my_name(Me);
    .findall(M, .member([M, _], Team) & M \== Me, Ms);
    for (.member(M, Ms)) { !tw_send(T, M, achieve, execute_team_plan(T)) };
    !!tw_cycle(T);
    if (tw_heartbeat(_, _)) { !!tw_heartbeat(T) };
    .wait(task_status(T, _) | plan_failed(T, _));
    if (task_status(T, S)) {
        ?tw_deadline(D);
        .wait(tw_all_acked_end(T), D, _);
        // A member that did not acknowledge is told once more (either message may be lost).
        .my_name(Me2);
        .findall(X, tw_member(T, X) & X \== Me2 & not tw_end_ack(T)[source(X)], Silent);
        if (Silent \== []) {
            for (.member(X, Silent)) { !tw_send_quietly(X, achieve, tw_end(T, S)) };
            .wait(tw_all_acked_end(T), D, _)
        }
    };
    if (task_status(T, impossible)) {
        if (not impossible_reason(T, _)) { +impossible_reason(T, unknown) };
        ?impossible_reason(T, Why);
        .fail(error(task_impossible), task(T), reason(Why))
    } elif (plan_failed(T, P)) {
        .fail(error(plan_failed), task(T), plan(P))
    }.
// The initiator tells the team before asking, but messages may overtake each other: wait
// for the team from L. A second request while the cycle runs (a duplicate) is ignored.
+!execute_team_plan(T)[source(L)] : not tw_is_initiator(T) & L \== self <- !tw_member_run(T, L).
+!tw_member_run(T, L) <-
    !tw_init;
    if (not initiator(T, L)) { ?tw_deadline(D); .wait(initiator(T, L), D, _) };
    if (not initiator(T, L)) { !tw_say(["no team for ", T]); .fail(error(no_team), task(T)) };
    !tw_take_cycle(T, Got);
    if (Got == yes) {
        .abolish(tw_stopped(T)); .abolish(tw_left(T)); .abolish(tw_running(T, _, _));
        !tw_cycle(T);
        .abolish(tw_cycling(T))
    }.
// Atomic: two requests (a duplicate) both waiting for the team must not start two cycles.
@tw_take_cycle[atomic]
+!tw_take_cycle(T, yes) : not tw_cycling(T) <- +tw_cycling(T).
+!tw_take_cycle(_, no).
// The initiator asks again for an end it was not told of.
+!tw_end(T, _S)[source(L)] : initiator(T, L) & task_status(T, _) <- .send(L, tell, tw_end_ack(T)).
+!tw_end(T, S)[source(L)] : initiator(T, L) <- +task_status(T, S).
+!tw_end(_, _).
+!execute_team_plan(T) <-
    !tw_say(["no team for ", T]);
    .fail(error(no_team), task(T)).

// Choose an action, execute it (in a lane of its own, so other ready actions start too),
// inform the team; until the task ends for me.
+!tw_cycle(T) : tw_ended(T) <- true.
+!tw_cycle(T) : tw_choice(T, A, I) <- +tw_running(T, A, I); !!tw_lane(T, A, I); !tw_cycle(T).
+!tw_cycle(T) <- ?tw_idle(Ms); .wait(tw_ended(T) | tw_choice(T, _, _), Ms, _); !tw_cycle(T).
-!tw_cycle(T)[error(E)] : not tw_ended(T) <-
    !tw_say(["execution cycle error ", E, "; going on"]); .wait(100); !tw_cycle(T).

+!tw_lane(T, A, I) <- !tw_do(T, A, I); .abolish(tw_running(T, A, I)).
-!tw_lane(T, A, I)[error(E)] <-
    .abolish(tw_running(T, A, I));
    if (not tw_ended(T)) { !tw_say(["performing ", A, " on ", I, " failed: ", E]) }.

// The cycle and every lane of T end (the task ended, the plan failed, the member left).
+!tw_drop_cycle(T) <-
    .drop_desire(tw_cycle(T));
    .drop_desire(tw_lane(T, _, _));
    .abolish(tw_running(T, _, _)); .abolish(tw_cycling(T)).

// A source action (no prerequisites) produces a new item, or Item = none: no more.
+!tw_do(T, A, new) <-
    !tw_perform(T, A, I, V, S);
    if (S == ok & .ground(I) & I \== none & outcome(T, A, I, _)) {
        !tw_say(["item ", I, " of ", A, " is already known: not reported again"])
    } elif (S == ok & .ground(I) & I \== none) {
        !tw_inform(T, A, I, V)
    } elif (S == ok & I == none) {
        !tw_exhausted(T, A)
    } elif (S == ok) {
        !tw_say(["perform of source action ", A, " must bind the item (or none)"]);
        !tw_release(T, A, new, failed(no_item))
    } else {
        !tw_release(T, A, new, S)
    }.
// Shares of a joint action's items (count(A, R, K), K > 1; synchronised(A)).
{ include("teamwork_joint.asl") }

// An action on an item: claimed from the initiator first (each is done once).
+!tw_do(T, A, I) <-
    !tw_claim(T, A, I, G);
    if (G == yes) {
        !tw_perform(T, A, I, V, S);
        if (S == ok) { !tw_inform(T, A, I, V) } else { !tw_release(T, A, I, S) }
    }.

// The application's hook: +!perform(Task, Action, Item, Outcome).
+!tw_perform(T, A, I, V, S) <-
    !perform(T, A, I, V0);
    if (.ground(V0)) { V = V0 } else { V = done };
    S = ok.
-!tw_perform(T, A, I, V, S) : tw_abandoning(T, A, I) <-
    .abolish(tw_abandoning(T, A, I)); S = abandoned; V = none.
-!tw_perform(_T, _A, I, V, S)[error(E)] <-
    if (not .ground(I)) { I = none };
    S = failed(E); V = none.
-!tw_perform(_T, _A, I, V, S) <-
    if (not .ground(I)) { I = none };
    S = failed(unknown); V = none.

// Atomic: telling the team and recording the outcome must not straddle a repair's
// change of team and its catch-up of the newcomers, or a newcomer misses the outcome.
+!tw_inform(T, _A, _I, _V) : tw_left(T) <- true.
@tw_inform[atomic]
+!tw_inform(T, A, I, V) <-
    !tw_tell_team(T, outcome(T, A, I, V));
    +outcome(T, A, I, V).

// With the items this member produced: an exhausted that overtakes an item's outcome
// does not end the task before the item is done.
@tw_exhausted[atomic]
+!tw_exhausted(T, A) <-
    .my_name(Me);
    .findall(I, outcome(T, A, I, _)[source(self)], Is);
    !tw_tell_team(T, tw_exhausted_items(T, A, Me, Is));
    +tw_exhausted_items(T, A, Me, Is);
    !tw_tell_team(T, exhausted(T, A, Me));
    +exhausted(T, A, Me).

// Outcomes reach every member; the producer and the initiator look for the end.
+outcome(T, A, I, V)[source(S)] <-
    .abolish(claimed(T, A, I, _)); .abolish(tw_claim_no(T, A, I, _, _));
    !tw_hook(outcome_received(T, A, I, V));
    if (tw_is_initiator(T)) { !tw_item_deadlines(T, I) };
    if (S == self | tw_is_initiator(T)) { !tw_check_end(T) }.

// Per-item deadlines, item_deadline(T, A, Ms) at the initiator: mission ms from the moment
// every prerequisite of A has an outcome for the item; A's outcome not there by then: the
// team is told task_status(T, impossible), impossible_reason(T, deadline(A, Item)).
+!tw_item_deadlines(T, I) <-
    for (item_deadline(T, A, D) & prerequisite(A, _) & not outcome(T, A, I, _) & not tw_item_watch(T, A, I) &
         not (prerequisite(A, Pre) & not outcome(T, Pre, I, _))) {
        +tw_item_watch(T, A, I);
        !!tw_watch_item(T, A, I, D)
    }.
+!tw_watch_item(T, A, I, D) <-
    .wait(outcome(T, A, I, _) | tw_ended(T), D, _);
    !tw_item_late(T, A, I, D).
// Atomic: of two items late at once, the first decides the reason the team is told.
@tw_item_late[atomic]
+!tw_item_late(T, A, I, D) :
        not outcome(T, A, I, _) & not tw_ended(T) & tw_is_initiator(T) & not impossible_reason(T, _) <-
    !tw_say(["item ", I, " of ", A, " for ", T, " passed its deadline (", D, " ms)"]);
    +impossible_reason(T, deadline(A, I));
    !end_task(T, impossible).
+!tw_item_late(_, _, _, _).
+exhausted(T, _A, _M)[source(S)] : S == self | tw_is_initiator(T) <- !tw_check_end(T).
+exhausted(_, _, _).

{ include("teamwork_claims.asl") }

// The application gives up an item it is performing (e.g. for a more urgent one).
+!abandon(T, A, I) <- +tw_abandoning(T, A, I); .fail_goal(perform(T, A, I, _)).

// ================================================================ termination

+!tw_check_end(T) : tw_ended(T) | tw_stopped(T) <- true.
+!tw_check_end(T) : task_achieved(T) <- !end_task(T, achieved).
// Only the initiator decides from the team's state: a member's view may lack an outcome
// still on its way (or lost), the initiator's is completed by the heartbeat's sync.
+!tw_check_end(T) : tw_is_initiator(T) & tw_all_done(T) <- !end_task(T, achieved).
+!tw_check_end(T) : task_irrelevant(T) <- !end_task(T, irrelevant).
+!tw_check_end(_T).

// Any member may end the task: achieved, impossible or irrelevant; the team is told.
+!end_task(T, _S) : task_status(T, _) <- true.
+!end_task(T, S) <-
    !tw_say(["task ", T, " ", S, ": telling the team"]);
    if (S == impossible & not impossible_reason(T, _)) { +impossible_reason(T, told) };
    if (S == impossible) { ?impossible_reason(T, Why); !tw_tell_team(T, impossible_reason(T, Why)) };
    !tw_tell_team(T, task_status(T, S));
    .findall(X, lost(T, X, _) & not tw_member(T, X), Gone);
    for (.member(X, Gone)) { !tw_send_quietly(X, tell, task_status(T, S)) };
    +task_status(T, S).

// Any member may declare the plan failed; the initiator then tries the task's next plan.
+!fail_plan(T) <- !fail_plan(T, told).
+!fail_plan(T, _Why) : plan_failed(T, _) | task_status(T, _) <- true.
+!fail_plan(T, Why) : team(T, P, _) <-
    !tw_say(["plan ", P, " for ", T, " failed (", Why, "): telling the team"]);
    !tw_tell_team(T, plan_failed(T, P));
    +plan_failed(T, P).
+!fail_plan(_, _).

+task_status(T, S) : not tw_stopped(T) <-
    +tw_stopped(T);
    !!tw_stop(T, S).
+task_status(_, _).
+plan_failed(T, _P) : not tw_stopped(T) <- +tw_stopped(T); !!tw_stop(T, plan_failed).
+plan_failed(_, _).

+!tw_stop(T, S) <-
    !tw_drop_cycle(T);
    if (S == plan_failed) {
        if (not tw_is_initiator(T)) { !tw_cleanup(T) }
    } else {
        if (not tw_is_initiator(T)) { !tw_say(["task ", T, " ended: ", S]) };
        if (.relevant_plans({+!task_ended(_, _)}, L) & L \== []) { !tw_run_hook(task_ended(T, S)) };
        // The initiator waits for these before its goal ends (so it may stop the MAS).
        if (initiator(T, Init) & not tw_is_initiator(T)) { !tw_send_quietly(Init, tell, tw_end_ack(T)) }
    }.
tw_all_acked_end(T) :- .my_name(Me) & not (tw_member(T, M) & M \== Me & not tw_end_ack(T)[source(M)]).

// ================================================================ repair, heartbeat

{ include("teamwork_repair.asl") }
