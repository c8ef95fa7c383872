{ include("test_assert.asl") }

@[test]
+!test_broken <- !assert_equals(1, .
