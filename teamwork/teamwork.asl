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

tw_deadline(D) :- formation_deadline(D).
tw_deadline(1000) :- not formation_deadline(_).
tw_policy(P, X) :- team_policy(P, X).
tw_policy(P, X) :- not team_policy(P, _) & team_policy(X).
tw_policy(P, minimal) :- not team_policy(P, _) & not team_policy(_).
tw_idle(Ms) :- idle_timeout(Ms).
tw_idle(2000) :- not idle_timeout(_).
tw_max_attempts(N) :- max_attempts(N).
tw_max_attempts(3) :- not max_attempts(_).
tw_heartbeat(Period, Timeout) :- heartbeat(Period, Timeout).
tw_heartbeat(1000, 3000) :- not heartbeat(_, _) & not heartbeat(off).
tw_link_grace(Ms) :- link_grace(Ms).
tw_link_grace(0) :- not link_grace(_).
// Robot link down (the NXT bridge's percept): no volunteering, no requirements to offer.
tw_offline :- nxt_disconnected(_, _).

// ---------------------------------------------------------------- requirements

tw_as_list(X, X) :- .list(X).
tw_as_list(X, [X]) :- not .list(X).
tw_action_reqs(A, Rs) :- action(A, X) & tw_as_list(X, L) & .union(L, [], Rs).
tw_action_reqs(A, []) :- not action(A, _).
tw_plan_reqs(P, Rs) :-
    plan(P, As) &
    .findall(R, .member(A, As) & tw_action_reqs(A, L) & .member(R, L), L0) &
    .union(L0, [], Rs).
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
    prerequisite(A, Pre1) & tw_can(T, Me, A) & tw_free(T, A) &
    outcome(T, Pre1, I, _) & not outcome(T, A, I, _) & not claimed(T, A, I, _) &
    not (prerequisite(A, Pre) & not outcome(T, Pre, I, _)) &
    tw_prio(T, A, I, Pr) & NP = -Pr & NIdx = -Idx.
tw_candidate(T, c(NP, 1, NIdx, new, A)) :-
    .my_name(Me) & team(T, P, _) & plan(P, As) & .nth(Idx, As, A) &
    tw_source(A) & tw_can(T, Me, A) & not exhausted(T, A, Me) & tw_free(T, A) &
    tw_prio(T, A, new, Pr) & NP = -Pr & NIdx = -Idx.
tw_choice(T, A, I) :- .findall(C, tw_candidate(T, C), L) & L \== [] & .sort(L, [c(_, _, _, I, A) | _]).

// Every source action exhausted by someone and by every member able to do it, and every
// item through every action that is not a source.
tw_all_done(T) :-
    team(T, P, Team) & plan(P, As) &
    not (.member(A, As) & tw_source(A) & not exhausted(T, A, _)) &
    not (.member(A, As) & tw_source(A) & .member([M, _], Team) & tw_can(T, M, A) & not exhausted(T, A, M)) &
    not (outcome(T, S, I, _) & tw_source(S) & .member(A, As) & not tw_source(A) & not outcome(T, A, I, _)).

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
+!tw_missing(R, A, M) : tw_impl(asl) <- .difference(R, A, M).
+!tw_missing(R, A, M) <- teamwork.missing(R, A, M).
-!tw_missing(R, A, M) <- +tw_impl(asl); .difference(R, A, M).

// Team = [[Agent, Assigned], ...], or none when the offers cannot cover Missing.
+!tw_cover(M, Offers, Pol, Team) : tw_impl(asl) <- !tw_cover_asl(M, Offers, Pol, Team).
+!tw_cover(M, Offers, Pol, Team) <- teamwork.cover(M, Offers, Team, Pol).
-!tw_cover(M, Offers, Pol, Team)[error_msg(Msg)] : .substring("was not found", Msg) <-
    +tw_impl(asl); !tw_cover_asl(M, Offers, Pol, Team).
-!tw_cover(_M, _Offers, _Pol, none).

+!tw_cover_asl(M0, Offers, Pol, Team) <-
    .union(M0, [], M);
    .findall(A, .member([A, _], Offers), As0);
    .union(As0, [], As);
    .findall([A, P],
             .member(A, As) &
             .findall(R, .member([A, Pr], Offers) & .member(R, Pr) & .member(R, M), P0) &
             .union(P0, [], P) & P \== [],
             Norm);
    if (M == []) { Team = [] }
    elif (Pol == all) { if (tw_covers(M, Norm)) { Team = Norm } else { Team = none } }
    else { .length(Norm, N); !tw_min_cover(M, Norm, 1, N, Team) }.
+!tw_min_cover(_M, _Norm, K, N, Team) : K > N <- Team = none.
+!tw_min_cover(M, Norm, K, _N, Team) : tw_combination(K, Norm, C) & tw_covers(M, C) <- Team = C.
+!tw_min_cover(M, Norm, K, N, Team) <- !tw_min_cover(M, Norm, K + 1, N, Team).
tw_combination(0, _, []).
tw_combination(K, [H | T], [H | C]) :- K > 0 & K1 = K - 1 & tw_combination(K1, T, C).
tw_combination(K, [_ | T], C) :- K > 0 & tw_combination(K, T, C).
tw_covers(M, Team) :- not (.member(R, M) & not (.member([_, P], Team) & .member(R, P))).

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
    .abolish(tw_grant(T, _, _, _)); .abolish(tw_failures(T, _, _, _)); .abolish(team(T, _, _));
    .abolish(initiator(T, _)); .abolish(lost(T, _, _)); .abolish(tw_left(T));
    .abolish(impossible_reason(T, _)); .abolish(tw_joined(T, _)); .abolish(tw_repairing(T));
    .abolish(tw_end_ack(T)); .abolish(tw_running(T, _, _)).

// ================================================================ 1. recognition

+!check_requirements(T) : tw_task_plans(T, [P | _]) <-
    ?tw_plan_reqs(P, Rs); ?tw_available(Av);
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

// ================================================================ 3. team formation

// Contract net: call for proposals with the missing requirements; after the deadline a
// cover of them among the volunteers; the team told to every member, who confirm.
+!form_team(T, P) <-
    .my_name(Me);
    ?tw_plan_reqs(P, Rs); ?tw_available(Av);
    !tw_missing(Rs, Av, M);
    .intersection(Rs, Av, Mine);
    !tw_note_requirements(T, P, Rs, M);
    if (M == []) { New = [] } else { !tw_recruit(T, P, M, [Me], New) };
    if (New = none(Still)) {
        !tw_say(["no team covers ", M, " for ", T, " with plan ", P, " by the deadline; nobody offered ", Still]);
        .fail(error(no_team_cover), missing(Still), task(T), plan(P))
    };
    .abolish(team(T, _, _)); .abolish(initiator(T, _)); .abolish(tw_joined(T, _));
    +initiator(T, Me);
    !tw_set_team(T, P, [[Me, Mine] | New]);
    ?tw_deadline(D);
    .wait(tw_all_joined(T, P, [[Me, Mine] | New]), D, _);
    .findall(A, .member([A, _], New) & not tw_joined(T, P)[source(A)], Silent);
    if (Silent \== []) {
        !tw_say(["no confirmation from ", Silent, ": they are left out"]);
        .findall([A, X], .member([A, X], [[Me, Mine] | New]) & not .member(A, Silent), Kept);
        ?tw_covered(Kept, Cov); .difference(M, Cov, Uncovered);
        if (Uncovered \== []) {
            !tw_set_team(T, P, [[Me, Mine]]);
            .fail(error(no_team_cover), missing(Uncovered), task(T), plan(P))
        };
        !tw_set_team(T, P, Kept)
    };
    ?team(T, P, Team);
    !tw_say(["team for ", T, " with plan ", P, ": ", Team]).

// New = [[Agent, Assigned], ...] covering Missing, or none(NobodyOffered).
+!tw_recruit(T, P, Missing, Exclude, New) <-
    !tw_next_round(Round);
    !tw_say(["call for proposals for ", T, " with plan ", P, ": missing ", Missing]);
    +tw_open(Round);
    .broadcast(tell, cfp(T, P, Missing, Round));
    ?tw_deadline(D);
    .wait(D);
    -tw_open(Round);
    .findall([A, O], propose(T, P, A, O, Round)[source(A)] & not .member(A, Exclude), Offers);
    .abolish(propose(_, _, _, _, Round));
    ?tw_policy(P, Pol);
    !tw_cover(Missing, Offers, Pol, Cover);
    if (Cover == none) {
        .findall(R, .member([_, O], Offers) & .member(R, O), Got);
        .difference(Missing, Got, Still);
        New = none(Still)
    } else {
        New = Cover
    }.

// A late or foreign proposal is dropped.
+propose(T, P, A, O, Round)[source(_S)] : not tw_open(Round) <- .abolish(propose(T, P, A, O, Round)).
+propose(_, _, _, _, _).

// Volunteering: I know the plan and have some of what is missing.
+cfp(T, P, Missing, Round)[source(L)] :
        plan(P, _) & tw_available(Av) & .intersection(Missing, Av, O) & O \== [] &
        .my_name(Me) & L \== Me & not tw_offline & not tw_left(T) &
        not (initiator(T, L) & tw_member(T, Me) & not tw_ended(T)) <-
    .abolish(cfp(T, P, Missing, Round));
    !tw_say(["volunteering for ", T, " (plan ", P, ", asked by ", L, ") with ", O]);
    .send(L, tell, propose(T, P, Me, O, Round)).
+cfp(T, P, Missing, Round) <- .abolish(cfp(T, P, Missing, Round)).

+!tw_set_team(T, P, Team) <-
    .abolish(team(T, _, _));
    +team(T, P, Team);
    !tw_tell_team(T, team(T, P, Team));
    !tw_hook(team_changed(T, P, Team)).

// A member learns its team (first time or after a repair).
+team(T, P, Team)[source(L)] : L \== self <-
    .findall(X, team(T, _, X) & X \== Team, Old);
    for (.member(X, Old)) { .abolish(team(T, _, X)) };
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
    if (task_status(T, _)) { ?tw_deadline(D); .wait(tw_all_acked_end(T), D, _) };
    if (task_status(T, impossible)) {
        if (not impossible_reason(T, _)) { +impossible_reason(T, unknown) };
        ?impossible_reason(T, Why);
        .fail(error(task_impossible), task(T), reason(Why))
    } elif (plan_failed(T, P)) {
        .fail(error(plan_failed), task(T), plan(P))
    }.
// The initiator tells the team just before asking: the team belief is there, but its
// +team plan (which records the initiator) may not have run yet, so wait for it.
+!execute_team_plan(T)[source(L)]
    : not tw_is_initiator(T) & (initiator(T, L) | team(T, _, _)[source(L)]) <-
    if (not initiator(T, L)) { ?tw_deadline(D); .wait(initiator(T, L), D, _) };
    .abolish(tw_stopped(T)); .abolish(tw_left(T)); .abolish(tw_running(T, _, _));
    !tw_cycle(T).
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
    .abolish(tw_running(T, _, _)).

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

@tw_exhausted[atomic]
+!tw_exhausted(T, A) <-
    .my_name(Me);
    !tw_tell_team(T, exhausted(T, A, Me));
    +exhausted(T, A, Me).

// Outcomes reach every member; the producer and the initiator look for the end.
+outcome(T, A, I, V)[source(S)] <-
    .abolish(claimed(T, A, I, _));
    !tw_hook(outcome_received(T, A, I, V));
    if (S == self | tw_is_initiator(T)) { !tw_check_end(T) }.
+exhausted(T, _A, _M)[source(S)] : S == self | tw_is_initiator(T) <- !tw_check_end(T).
+exhausted(_, _, _).

// ---- claims, arbitrated by the initiator in arrival order

+!tw_claim(T, A, I, G) : tw_is_initiator(T) <- .my_name(Me); !tw_grant(T, A, I, Me, G).
+!tw_claim(T, A, I, G) : initiator(T, L) <-
    .abolish(tw_grant(T, A, I, _));
    !tw_send(T, L, achieve, tw_claim_request(T, A, I));
    ?tw_idle(Ms);
    .wait(tw_grant(T, A, I, _), Ms, _);
    if (tw_grant(T, A, I, yes)) { G = yes } else { G = no };
    .abolish(tw_grant(T, A, I, _)).
+!tw_claim(_T, _A, _I, no).

+!tw_claim_request(T, A, I)[source(M)] <- !tw_grant(T, A, I, M, G); .send(M, tell, tw_grant(T, A, I, G)).

@tw_grant_yes[atomic]
+!tw_grant(T, A, I, M, G) :
        tw_member(T, M) & not tw_ended(T) & not claimed(T, A, I, _) & not outcome(T, A, I, _) <-
    +claimed(T, A, I, M);
    G = yes;
    !tw_tell_team(T, claimed(T, A, I, M)).
+!tw_grant(_T, _A, _I, _M, G) <- G = no.

// ---- releasing an item (the perform failed or was abandoned): back to the pool

+!tw_release(T, A, I, Why) : tw_is_initiator(T) <- .my_name(Me); !tw_do_release(T, A, I, Me, Why).
+!tw_release(T, A, I, Why) : initiator(T, L) <-
    .abolish(claimed(T, A, I, _));
    !tw_send(T, L, achieve, tw_release_request(T, A, I, Why)).
+!tw_release(_, _, _, _).

+!tw_release_request(T, A, I, Why)[source(M)] <- !tw_do_release(T, A, I, M, Why).

@tw_release[atomic]
+!tw_do_release(T, A, I, M, Why) <-
    if (claimed(T, A, I, M)) {
        .abolish(claimed(T, A, I, M));
        !tw_untell_team(T, claimed(T, A, I, M))
    };
    !tw_say([M, " released ", A, " on ", I, " (", Why, ")"]);
    if (Why \== abandoned) {
        if (tw_failures(T, A, I, N0)) { N = N0 + 1 } else { N = 1 };
        .abolish(tw_failures(T, A, I, _)); +tw_failures(T, A, I, N);
        ?tw_max_attempts(Max);
        if (N >= Max) { !fail_plan(T, attempts(A, I, N)) }
    }.

// The application gives up an item it is performing (e.g. for a more urgent one).
+!abandon(T, A, I) <- +tw_abandoning(T, A, I); .fail_goal(perform(T, A, I, _)).

// ================================================================ termination

+!tw_check_end(T) : tw_ended(T) | tw_stopped(T) <- true.
+!tw_check_end(T) : task_achieved(T) <- !end_task(T, achieved).
+!tw_check_end(T) : tw_all_done(T) <- !end_task(T, achieved).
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

// ================================================================ repair

// Ways a member is noticed lost: member_lost(A) added by the application or a bridge;
// its robot's link down (nxt_disconnected at the member itself); an explicit leave; a
// missed heartbeat; a message that cannot be delivered.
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
+nxt_disconnected(_, Why) : tw_link_grace(G) & G > 0 <-
    .wait(nxt_connected(_), G, Waited);
    if (Waited >= G - 1 & not nxt_connected(_) & nxt_disconnected(_, _)) { !tw_link_lost(Why) }.
+nxt_disconnected(_, Why) <-
    if (not nxt_connected(_)) { !tw_link_lost(Why) }.
+!tw_link_lost(Why) <-
    .findall(T, initiator(T, _) & not task_status(T, _) & not tw_left(T), Ts);
    for (.member(T, Ts)) { !leave_team(T, nxt_disconnected(Why)) }.
// Only a link still up counts: one that dropped again before this plan ran (HELLO and a bad
// frame in one read) has a new nxt_disconnected percept with its own grace check, which must
// not be removed here (the member would rejoin and never be declared lost). The bridge
// removes its own percept on a reconnect; only told ones are removed here.
+nxt_connected(_) : nxt_connected(_) <-
    for (nxt_disconnected(R, W)[source(S)] & S \== percept) { -nxt_disconnected(R, W)[source(S)] };
    .findall(T, tw_left(T) & initiator(T, _) & not task_status(T, _), Ts);
    for (.member(T, Ts)) { !rejoin_team(T) }.
+nxt_connected(_).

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
    for (.member(c(A, I), Cs)) {
        .abolish(claimed(T, A, I, X));
        !tw_untell_team(T, claimed(T, A, I, X));
        !tw_say([A, " on ", I, " returns to the pool"])
    };
    ?tw_plan_reqs(P, Rs); ?tw_covered(Kept, Cov);
    .difference(Rs, Cov, Missing);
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
+!tw_bring_up_to_date(T, Ms) <-
    .findall(outcome(T, A, I, V), outcome(T, A, I, V), Os);
    .findall(claimed(T, A, I, W), claimed(T, A, I, W), Cs);
    .findall(exhausted(T, A, W), exhausted(T, A, W), Es);
    .concat(Os, Cs, L1); .concat(L1, Es, All);
    for (.member(M, Ms)) { !tw_send(T, M, tell, All) }.

// ---- heartbeat: heartbeat(PeriodMs, TimeoutMs) at the initiator, default (1000, 3000);
// heartbeat(off) disables it

+!tw_heartbeat(T) : task_status(T, _) | plan_failed(T, _) <- true.
+!tw_heartbeat(T) : tw_heartbeat(Period, Timeout) <-
    .wait(Period);
    .my_name(Me);
    .findall(M, tw_member(T, M) & M \== Me, Ms);
    for (.member(M, Ms)) { !tw_ping(T, M, Timeout) };
    !tw_heartbeat(T).
+!tw_heartbeat(_).
+!tw_ping(T, _M, _Timeout) : task_status(T, _) | plan_failed(T, _) <- true.
+!tw_ping(T, M, Timeout) <-
    .send(M, askOne, tw_alive(T), Answer, Timeout);
    if (Answer == timeout | Answer == false) { !tw_lost(T, M, no_heartbeat) }.
-!tw_ping(T, M, _) <- !tw_lost(T, M, unreachable).
