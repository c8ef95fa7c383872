{ include("test_assert.asl") }

!start.
+!start <- +started.

@[test]
+!test_without_goals <- !assert_false(started).

@[test, initial_goals]
+!test_with_goals <- .wait(started, 1000); !assert_true(started).
