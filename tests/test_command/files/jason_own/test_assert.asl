// Reports as Jason's own test_assert.asl does (written for this test): a belief
// test(Test, passed|failed, Src, Line)[Assertion] per assertion, and the test goes on.
+!assert_equals(X, Y) : X == Y <- +test(t, passed, "uses_jasons.asl", 3)[assert_equals(X, Y)].
+!assert_equals(X, Y) <- +test(t, failed, "uses_jasons.asl", 4)[assert_equals(X, Y)].
