// Per-item deadlines in `teamd test` form: item_deadline(move, lift, Ms) at the spotter (the
// initiator), from the moment a box is spotted; lifting takes each lifter 100 mission ms.
// Run: teamd test tests/teamwork/projects/boxes
{ include("spotter.asl") }
{ include("test_assert.asl") }

@[test, timeout(20000)]
+!test_an_item_late_makes_the_task_impossible <-
    +item_deadline(move, lift, 30);
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl");
    !expect_deadline.
+!expect_deadline <- !check_requirements(move); !force_failure("achieved after a missed deadline").
-!expect_deadline[error(task_impossible), reason(R)] <-
    !assert_equals(deadline(lift, box(1)), R);
    // the members were told why
    .wait(300);
    .send(lifter1, askOne, impossible_reason(move, _), impossible_reason(move, W));
    !assert_equals(deadline(lift, box(1)), W).

@[test, timeout(20000)]
+!test_items_in_time_end_achieved <-
    +item_deadline(move, lift, 5000);
    .create_agent(lifter1, "lifter.asl"); .create_agent(lifter2, "lifter.asl");
    !check_requirements(move);
    .findall(K, outcome(move, lift, box(K), _), Bs);
    !assert_equals(3, .length(Bs)).
