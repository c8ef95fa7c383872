{ include("test_assert.asl") }

value(4).

@[test]
+!test_passes <- !assert_equals(1, 1).

@[test]
+!test_wrong_value <-
    ?value(V);
    !assert_equals(4, V);
    !assert_equals(3, V);
    .print("not reached").

@[test]
+!test_failing_plan <-
    !assert_true(value(4));
    X = 1;
    .nth(5, [a], Y).

@[test]
+!test_no_plan <- !undefined_goal.

@[test]
+!test_forced <- !force_failure("told to fail").

@[test]
+!test_quoted <- !assert_equals("<a & 'b'>", "x\"y").
