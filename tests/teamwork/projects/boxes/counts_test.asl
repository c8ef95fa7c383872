// Counts in `teamd test` form: a requirement asking for two members (count(lift, arm, 2)),
// checked by recognition, formation and repair. This agent is the spotter; each test creates
// its lifters and runs the mission to its end.
// Run: teamd test tests/teamwork/projects/boxes
{ include("spotter.asl") }
{ include("test_assert.asl") }

// Every box lifted by two distinct members: its outcome is the shares' [by(M1, lifted(M1)),
// by(M2, lifted(M2))].
+!check_lifted(N) <-
    .findall(K-L, outcome(move, lift, box(K), L), Bs);
    !assert_equals(N, .length(Bs));
    for (.member(_-L, Bs)) { !assert_true(L = [by(M1, lifted(M1)), by(M2, lifted(M2))] & M1 \== M2) }.

@[test, timeout(20000)]
+!test_two_lifters_are_missing_and_both_join <-
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl"); .create_agent(lifter3, "lifter.asl");
    !check_requirements(move);
    ?missing_requirements(move, boxes, M);
    !assert_equals([count(arm, 2)], M);
    ?team(move, boxes, Team); .my_name(Me);
    !assert_equals([[Me, [eye]], [lifter1, [arm]], [lifter2, [arm]]], Team);
    !check_lifted(3).

@[test, timeout(20000)]
+!test_an_initiator_with_an_arm_counts_as_one <-
    +arm(yes);
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl");
    !check_requirements(move);
    ?missing_requirements(move, boxes, M);
    !assert_equals([arm], M);
    ?team(move, boxes, Team); .my_name(Me);
    !assert_equals([[Me, [arm, eye]], [lifter1, [arm]]], Team);
    !check_lifted(3).

@[test, timeout(20000)]
+!test_one_lifter_is_no_cover <-
    .create_agent(lifter1, "lifter.asl");
    // one arm offered, one more lacking
    !expect_failure([arm]).
+!expect_failure(_Rs) <- !check_requirements(move); !force_failure("a team with one lifter").
-!expect_failure(Rs)[error(task_impossible), reason(no_plan_left([boxes-no_team_cover(Missing)]))] <-
    !assert_equals(Rs, Missing).

// Losing one of two lifters while a third can step in: repair, not impossible.
@[test, timeout(20000)]
+!test_losing_one_of_two_lifters_repairs <-
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl");
    .create_agent(lifter3, "lifter.asl");
    !!lose_when(lifter2, 1);
    !check_requirements(move);
    ?lost(move, lifter2, _);
    ?team(move, boxes, Team); .my_name(Me);
    !assert_equals([[Me, [eye]], [lifter1, [arm]], [lifter3, [arm]]], Team);
    !check_lifted(3).

// The same with nobody to step in: impossible, uncovered([arm]).
@[test, timeout(20000)]
+!test_losing_one_of_two_lifters_alone_is_impossible <-
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl");
    !!lose_when(lifter2, 1);
    !expect_uncovered.
+!expect_uncovered <- !check_requirements(move); !force_failure("achieved without a second lifter").
-!expect_uncovered[error(task_impossible), reason(R)] <- !assert_equals(uncovered([arm]), R).

// Kills Agent once N boxes have been spotted (a plain member lost at a moment of the mission).
+!lose_when(Agent, N) <-
    .wait(.count(outcome(move, spot, _, _), K) & K >= N);
    .kill_agent(Agent).

// Three lifters in the team (policy all): each box by two of them, never one lifter twice,
// each share once, under delayed, overtaken and duplicated messages.
@[test, timeout(30000), message_faults("delay=0-40,reorder=0.2,dup=0.2,seed=9")]
+!test_three_lifters_each_box_by_two_distinct_under_faults <-
    +team_policy(all);
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl"); .create_agent(lifter3, "lifter.asl");
    !check_requirements(move);
    ?team(move, boxes, Team);
    !assert_equals(4, .length(Team));
    !check_lifted(3);
    .findall(S, outcome(move, lift, share(_, S), _), Shares);
    !assert_equals(6, .length(Shares)).
