{ include("test_assert.asl") }
@[test] +!test_a <- !assert_true(true).
