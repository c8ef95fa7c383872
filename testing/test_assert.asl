// teamd's test assertions: Jason 3.3's test_assert API (`!assert_equals(Expected, Actual)`
// and the rest) for `teamd test`, written for teamd. Each assertion is an achievement goal;
// the checks and messages are the C++ actions teamd_test.* of the test command
// (cli/test_actions.cpp), which count passed assertions and end the test at the first one
// that fails. Included by `{ include("test_assert.asl") }`, and standing in for Jason's
// `$jasonJar/test/jason/inc/test_assert.asl` when that is not found (docs/testing.md).

@teamd_assert_equals[atomic]
+!assert_equals(Expected, Actual) <- teamd_test.check(assert_equals(Expected, Actual)).
@teamd_assert_equals_tolerance[atomic]
+!assert_equals(Expected, Actual, Tolerance) <- teamd_test.check(assert_equals(Expected, Actual, Tolerance)).
@teamd_assert_not_equals[atomic]
+!assert_not_equals(Unexpected, Actual) <- teamd_test.check(assert_not_equals(Unexpected, Actual)).

// A formula holds when the agent can prove it now (beliefs, rules, relations, actions).
@teamd_assert_true[atomic]
+!assert_true(Formula) : Formula <- teamd_test.passed(assert_true(Formula)).
@teamd_assert_true_failed[atomic]
+!assert_true(Formula) <- teamd_test.failed(assert_true(Formula)).
@teamd_assert_false[atomic]
+!assert_false(Formula) : not Formula <- teamd_test.passed(assert_false(Formula)).
@teamd_assert_false_failed[atomic]
+!assert_false(Formula) <- teamd_test.failed(assert_false(Formula)).

@teamd_assert_contains[atomic]
+!assert_contains(List, Item) <- teamd_test.check(assert_contains(List, Item)).
@teamd_assert_not_contains[atomic]
+!assert_not_contains(List, Item) <- teamd_test.check(assert_not_contains(List, Item)).
@teamd_assert_greater_than[atomic]
+!assert_greater_than(X, Y) <- teamd_test.check(assert_greater_than(X, Y)).
@teamd_assert_greater_than_equals[atomic]
+!assert_greater_than_equals(X, Y) <- teamd_test.check(assert_greater_than_equals(X, Y)).
@teamd_assert_between[atomic]
+!assert_between(X, Min, Max) <- teamd_test.check(assert_between(X, Min, Max)).

@teamd_force_pass[atomic]
+!force_pass <- teamd_test.passed(force_pass).
@teamd_force_failure[atomic]
+!force_failure(Message) <- teamd_test.failed(force_failure(Message)).
