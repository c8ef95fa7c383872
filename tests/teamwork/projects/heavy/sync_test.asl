// Synchronised joint performs in `teamd test` form: with synchronised(lift) the two lifters'
// performs of one box happen together (each waits for the other), the carry waits for both,
// and a lifter failing or lost halfway stops its partner: both shares return to the pool and
// the box is lifted again together. This agent is the spotter (the initiator) and carries.
// Run: teamd test tests/teamwork/projects/heavy
{ include("teamwork.asl") }
{ include("heavy_plans.asl") }
{ include("test_assert.asl") }
mission(move, heavy).
available_requirements([eye]).
boxes([1, 2, 3]).
heartbeat(300, 900).
real_time_floor(500).

+!perform(move, spot, box(K), at(K)) : boxes([K | Rest]) <- .wait(50); -+boxes(Rest).
+!perform(move, spot, none, _) : boxes([]).
+!perform(move, carry, Box, carried) <- .nano_time(C); +carry_start(Box, C); .wait(20).

// lifter1 lifts in 200 ms, lifter2 in 600: unsynchronised, lifter1 would lift box 2 alone
// while lifter2 still holds box 1.
+!lifters(Ls) <-
    for (.member(L, Ls)) { .create_agent(L, "heavy_lifter.asl") };
    .send(lifter2, tell, lift_ms(600)).

// Every box: lifted by two distinct members whose lifts overlap in time, carried only after
// every lift of it ended.
+!check_boxes(N) <-
    .findall(B, outcome(move, lift, B, _) & not B = share(_, _), Bs);
    !assert_equals(N, .length(Bs));
    for (.member(B, Bs)) { !check_together(B) }.
+!check_together(B) <-
    ?outcome(move, lift, B, [by(M1, lifted(M1)), by(M2, lifted(M2))]);
    !assert_true(M1 \== M2);
    !assert_true(lift_span(B, M1, S1, E1) & lift_span(B, M2, S2, E2) & S1 < E2 & S2 < E1);
    // and they started at one moment (the go's: sync_margin after it; 150 ms allows for a
    // loaded machine's scheduling, unsynchronised they start 400 ms or more apart)
    .findall(D, lift_span(B, M1, S1, _) & lift_span(B, M2, S2, _) & D = math.abs(S1 - S2) / 1000000, Ds);
    .min(Ds, Skew);
    !assert_between(Skew, 0, 150);
    .findall(E, lift_span(B, _, _, E), Es); .max(Es, Last);
    ?carry_start(B, C);
    !assert_greater_than(C, Last).

@[test, timeout(20000)]
+!test_two_lifters_lift_each_box_together <-
    !lifters([lifter1, lifter2]);
    !check_requirements(move);
    !check_boxes(3).

// lifter1 drops box 1 halfway: lifter2's running lift is stopped (it never ends), both lift
// it again together.
@[test, timeout(20000)]
+!test_a_failed_share_stops_the_partner_and_both_retry <-
    !lifters([lifter1, lifter2]);
    .send(lifter1, tell, fail_first(box(1)));
    !check_requirements(move);
    !assert_true(lift_start(box(1), lifter2, S) & not lift_span(box(1), lifter2, S, _));
    !check_boxes(3).

// lifter2 killed halfway through its first lift: its partner stops, lifter3 steps in.
@[test, timeout(20000)]
+!test_a_lifter_lost_halfway_is_replaced_and_the_box_lifted_again <-
    +team_policy(all);
    !lifters([lifter1, lifter2, lifter3]);
    !!kill_when_lifting(lifter2);
    !check_requirements(move);
    ?lost(move, lifter2, _);
    !check_boxes(3);
    !assert_false(outcome(move, lift, _, L) & .member(by(lifter2, _), L)).
+!kill_when_lifting(A) <- .wait(lift_start(_, A, _)); .wait(150); .kill_agent(A).

// Three lifters under delayed, overtaken and duplicated messages: still two together per box,
// starting at one moment (the go's start moment is further ahead than the messages' delays).
@[test, timeout(30000), message_faults("delay=0-40,reorder=0.2,dup=0.2,seed=3")]
+!test_three_lifters_together_under_message_faults <-
    +team_policy(all);
    +sync_margin(150);    // more than a go message takes here (up to 80 ms)
    !lifters([lifter1, lifter2, lifter3]);
    !check_requirements(move);
    !check_boxes(3).
