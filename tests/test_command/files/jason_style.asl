// A test file in the style of Jason 3.3's own: tester_agent.asl is not beside this file,
// so teamd's stands in for it.
{ include("tester_agent.asl") }

sum(X, Y, R) :- R = X + Y.

+!make_rain <- ?sum(1, 2, _); +raining.

@[atomic, test]
+!test_sum <- ?sum(1.3, 2.6, R); !assert_equals(3.9, R, 0.1).

@[atomic, test]
+!test_make_rain <-
    .abolish(raining);
    !assert_false(raining);
    !make_rain;
    !assert_true(raining).
