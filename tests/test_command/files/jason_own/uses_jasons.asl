{ include("test_assert.asl") }   // the one beside this file: teamd's is not used
@[test] +!test_good <- !assert_equals(1, 1).
@[test] +!test_bad <- !assert_equals(1, 2); .print(goes_on).
