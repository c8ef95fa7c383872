// The three-role team (find: this agent, the boss; fix: fixer1, fixer2; check: checker;
// four items) in `teamd test` form, the scenarios of tests/teamwork/property_test.cpp: under
// message faults every item goes through every action exactly once and nobody is lost; a
// fixer lost at a mission time, the other takes over; the only checker lost, the task is
// impossible. Run: teamd test tests/teamwork/projects/property/chain_test.asl
{ include("boss.asl") }
{ include("test_assert.asl") }

+!at(Ms, kill(A)) <- .wait(Ms); .kill_agent(A).
+!create_team <-
    .create_agent(fixer1, "fixer.asl"); .create_agent(fixer2, "fixer.asl"); .create_agent(checker, "checker.asl").
+!assert_each_item_once <-
    for (.member(A, [find, fix, check])) {
        .findall(I, outcome(job, A, I, _), Is);
        .sort(Is, S);
        !assert_equals([item(1), item(2), item(3), item(4)], S)
    }.

@[test, timeout(30000), message_faults("delay=0-50,reorder=0.2,dup=0.1,seed=11")]
+!test_under_message_faults_each_item_once_nobody_lost <-
    !create_team;
    !check_requirements(job);
    !assert_each_item_once;
    !assert_false(lost(job, _, _)).

@[test, timeout(30000), message_faults("delay=0-30,reorder=0.1,seed=12")]
+!test_a_fixer_lost_at_150_ms_the_other_takes_over <-
    !create_team;
    !!at(150, kill(fixer2));
    !check_requirements(job);
    !assert_each_item_once;
    !assert_true(lost(job, fixer2, _)).

@[test, timeout(30000)]
+!test_the_only_checker_lost_the_task_is_impossible <-
    !create_team;
    !!at(150, kill(checker));
    !expect_impossible.
+!expect_impossible <- !check_requirements(job); !force_failure("achieved without a checker").
-!expect_impossible[error(task_impossible), reason(R)] <- !assert_equals(uncovered([gauge]), R).
