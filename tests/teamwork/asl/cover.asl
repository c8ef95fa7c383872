// The library's cover and missing, in `teamd test` form: the C++ helpers (teamwork.cover,
// teamwork.missing) and the AgentSpeak fallbacks of teamwork_cover.asl give the same
// teams, and the teams expected (tests/teamwork/cover_test.cpp checks the C++ side alone).
// Run: teamd test tests/teamwork/asl
{ include("teamwork.asl") }
{ include("test_assert.asl") }

// !same_cover(Required, Offers, Policy, Expected): both implementations give Expected.
+!same_cover(M, Offers, Pol, Expected) <-
    if (teamwork.cover(M, Offers, T1, Pol)) { Cpp = T1 } else { Cpp = none };
    !tw_cover_asl(M, Offers, Pol, Asl);
    !assert_true(Cpp == Expected);
    !assert_true(Asl == Expected).

@[test]
+!test_one_requirement_two_volunteers_first_by_name <-
    !same_cover([r2], [[doctor2, [r2]], [doctor1, [r2]]], minimal, [[doctor1, [r2]]]).

@[test]
+!test_fewer_members_preferred <-
    !same_cover([r1, r2, r3], [[z, [r1, r2, r3]], [a, [r1]], [b, [r2]], [c, [r3]]], minimal, [[z, [r1, r2, r3]]]).

@[test]
+!test_only_missing_requirements_assigned <-
    !same_cover([r1, r2, r3, r4],
                [[e, [r4, r1]], [d, [r2]], [c, [r3, r2]], [b, [r1, r5]], [a, [r4]], [e, [r3]]],
                minimal, [[c, [r2, r3]], [e, [r1, r3, r4]]]).

@[test]
+!test_no_cover <-
    !same_cover([r2, r9], [[a, [r2]], [b, [r3]]], minimal, none);
    !same_cover([r2], [[a, [r3]], [b, []]], all, none);
    !same_cover([], [[a, [r2]]], minimal, []).

@[test]
+!test_cheapest_bids <-
    !same_cover([r1, r2], [[a, [r1, r2], 10], [b, [r1], 3], [c, [r2], 4]], cheapest, [[b, [r1]], [c, [r2]]]);
    !same_cover([r1, r2], [[a, [r1, r2], 7], [b, [r1], 3], [c, [r2], 4]], cheapest, [[a, [r1, r2]]]);
    // c's least bid (2) counts
    !same_cover([r1], [[b, [r1], 5], [a, [r1], 5], [c, [r1], 2], [c, [r1], 9]], cheapest, [[c, [r1]]]).

@[test]
+!test_missing_is_a_sorted_set_difference <-
    teamwork.missing([r3, r1, r2, r1], [r2], M1);
    !assert_true(M1 == [r1, r3]);
    teamwork.missing([a, b], [a, b, c], M2);
    !assert_equals([], M2);
    !tw_missing([r3, r1], [], M3);
    !assert_equals([r1, r3], M3).

// Counts: count(R, K) needs K distinct members providing R.
@[test]
+!test_counted_requirements_need_distinct_members <-
    !same_cover([count(arm, 2)], [[c, [arm]], [a, [arm]], [b, [arm]]], minimal, [[a, [arm]], [b, [arm]]]);
    !same_cover([count(arm, 2), eye], [[z, [arm, eye]], [a, [arm]]], minimal, [[a, [arm]], [z, [arm, eye]]]);
    // one member counts once, however many offers it makes
    !same_cover([count(arm, 2)], [[a, [arm]], [a, [arm]]], minimal, none);
    !same_cover([count(arm, 3)], [[a, [arm]], [b, [arm]]], all, none);
    !same_cover([count(arm, 2)], [[a, [arm]], [b, [arm]], [c, [eye]]], all, [[a, [arm]], [b, [arm]]]);
    !same_cover([count(arm, 2)], [[a, [arm], 5], [b, [arm], 1], [c, [arm], 2]], cheapest, [[b, [arm]], [c, [arm]]]).

@[test]
+!test_missing_counts_the_agents_own_requirement_as_one <-
    teamwork.missing([count(arm, 2), eye], [arm], M1);
    !assert_equals([arm, eye], M1);
    teamwork.missing([eye, count(arm, 3)], [], M2);
    !assert_equals([count(arm, 3), eye], M2);
    !tw_missing([count(arm, 2), eye], [arm], M3);
    !assert_equals([arm, eye], M3);
    !tw_missing([eye, count(arm, 3)], [], M4);
    !assert_equals([count(arm, 3), eye], M4).
