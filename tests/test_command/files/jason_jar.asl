{ include("$jasonJar/test/jason/inc/test_assert.asl") }

@[test]
+!test_jar_include <- !assert_equals(2, 1 + 1).
