// The minesweepers example (examples/minesweepers) in `teamd test` form: this agent is the
// sweeper (the initiator); each test creates the arena and the robots from the example's
// files and runs the mission to its end: plan detonate cannot be covered, plan sweep clears
// the field, every mine detected, disarmed and removed exactly once; a defuser lost at a
// mission time, the other goes on; the only lifter lost, the task is impossible.
// The example's folder must be on the library path (its files are not copied here):
// Run: TEAMD_PATH=examples/minesweepers teamd test tests/teamwork/projects/minesweepers
{ include("sweeper.asl") }
{ include("test_assert.asl") }

+!create_robots(Rs) <-
    .create_agent(arena, "../../../../examples/minesweepers/arena.asl");
    for (.member(R-F, Rs)) { .concat("../../../../examples/minesweepers/", F, P); .create_agent(R, P) }.
// Kills A once N mines are removed (the arena never answers a call for proposals, so each
// formation waits for its deadline: a moment of the mission is better named by its progress).
+!lose_when(A, N) <- .wait(.count(outcome(clear_field, remove, _, _), K) & K >= N); .kill_agent(A).
+!assert_each_mine_once <-
    for (.member(A, [detect, disarm, remove])) {
        .findall(M, outcome(clear_field, A, M, _), Ms);
        .sort(Ms, S);
        !assert_equals([m1, m2, m3, m4, m5], S)
    };
    .send(arena, askOne, field(Armed, Disarmed, Removed), field(Armed, Disarmed, Removed));
    !assert_equals(f(0, 0, 5), f(Armed, Disarmed, Removed)).

@[test, timeout(30000)]
+!test_the_team_clears_the_field <-
    !create_robots([defuser1-"defuser.asl", defuser2-"defuser.asl", lifter-"lifter.asl"]);
    !check_requirements(clear_field);
    ?team(clear_field, sweep, Team); .my_name(Me);
    !assert_equals([[Me, [metal_detector]], [defuser1, [voltage_sensor]], [defuser2, [voltage_sensor]],
                    [lifter, [robotic_arm]]], Team);
    !assert_each_mine_once.

@[test, timeout(30000)]
+!test_a_defuser_lost_the_other_goes_on <-
    !create_robots([defuser1-"defuser.asl", defuser2-"defuser.asl", lifter-"lifter.asl"]);
    !!lose_when(defuser2, 1);
    !check_requirements(clear_field);
    !assert_true(lost(clear_field, defuser2, _));
    !assert_each_mine_once.

@[test, timeout(30000)]
+!test_the_only_lifter_lost_the_field_cannot_be_cleared <-
    !create_robots([defuser1-"defuser.asl", defuser2-"defuser.asl", lifter-"lifter.asl"]);
    !!lose_when(lifter, 1);
    !expect_impossible.
+!expect_impossible <- !check_requirements(clear_field); !force_failure("cleared without a lifter").
-!expect_impossible[error(task_impossible), reason(R)] <- !assert_equals(uncovered([robotic_arm]), R).
