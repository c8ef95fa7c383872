// Every assertion of the harness, holding. `teamd test` runs each @[test] plan in a fresh
// agent: the beliefs and rules below are there, the initial goal is not run.
{ include("test_assert.asl") }

count(3).
double(X, Y) :- Y = X * 2.
started :- false.

!never_run_by_tests.
+!never_run_by_tests <- +started_by_goal.

+!add(N) : count(C) <- -+count(C + N).

@[test]
+!test_equals <-
    ?double(21, Y);
    !assert_equals(42, Y);
    !assert_equals("text", "text");
    !assert_equals(f(a, [1, 2]), f(a, [1, 2]));
    !assert_equals([1, 2, 3], [3, 2, 1]);   // lists as sets, as in Jason
    !assert_equals(3.33, 10 / 3, 0.01);
    !assert_not_equals(a, b).

@named[test]
+!test_beliefs <-
    !assert_true(count(3));
    !assert_false(started_by_goal);
    !add(2);
    !assert_true(count(5) & not count(3));
    !assert_false(count(X) & X > 5).

@[atomic, test]
+!test_lists_and_numbers <-
    !assert_contains([a, b, c], b);
    !assert_contains([f(1), g(2)], g(_));   // a pattern: some member unifies, as .member
    !assert_not_contains([a, b, c], d);
    !assert_greater_than(3, 2);
    !assert_greater_than_equals(3, 3);
    !assert_between(5, 1, 10);
    !force_pass.

@[test]
+!test_fresh_agent <-
    // test_beliefs changed count(3) in its own agent, not in this one
    !assert_true(count(3)).
