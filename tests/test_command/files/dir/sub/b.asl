{ include("test_assert.asl") }
@[test] +!test_b1 <- !assert_equals(b, b).
@[test] +!test_b2 <- !assert_greater_than(2, 1).
