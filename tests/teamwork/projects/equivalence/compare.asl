// Runs teamwork.cover / teamwork.missing (C++) and the library's AgentSpeak fallbacks on
// the same cases and prints whether they agree. Needs register_teamwork_actions.
{ include("teamwork.asl") }
case(1, [r2], [[doctor2, [r2]], [doctor1, [r2]]], minimal).
case(2, [r2, r3], [[a, [r2]], [b, [r3]], [c, [r2, r3]]], minimal).
case(3, [r2, r3], [[a, [r2]], [b, [r3]], [c, [r2, r3]]], all).
case(4, [r2, r9], [[a, [r2]], [b, [r3]]], minimal).
case(5, [], [[a, [r2]]], minimal).
case(6, [r1, r2, r3, r4], [[e, [r4, r1]], [d, [r2]], [c, [r3, r2]], [b, [r1, r5]], [a, [r4]], [e, [r3]]], minimal).
case(7, [r2], [[a, [r3]], [b, []]], all).
case(8, [r1, r2, r3], [[z, [r1, r2, r3]], [a, [r1]], [b, [r2]], [c, [r3]]], minimal).
case(9, [r1, r2], [[a, [r1, r2], 10], [b, [r1], 3], [c, [r2], 4]], cheapest).
case(10, [r1, r2], [[a, [r1, r2], 7], [b, [r1], 3], [c, [r2], 4]], cheapest).
case(11, [r1], [[b, [r1], 5], [a, [r1], 5], [c, [r1], 2], [c, [r1], 9]], cheapest).
missing_case(1, [r3, r1, r2, r1], [r2]).
missing_case(2, [a, b], [a, b, c]).
missing_case(3, [], [a]).

!compare.
+!compare <-
    for (case(N, M, O, Pol)) {
        if (teamwork.cover(M, O, T1, Pol)) { R1 = T1 } else { R1 = none };
        !tw_cover_asl(M, O, Pol, R2);
        if (R1 == R2) { .print("cover ", N, " same ", R1) } else { .print("cover ", N, " differ ", R1, " / ", R2) }
    };
    for (missing_case(N, R, A)) {
        teamwork.missing(R, A, M1);
        .difference(R, A, M2);
        if (M1 == M2) { .print("missing ", N, " same ", M1) } else { .print("missing ", N, " differ ", M1, " / ", M2) }
    };
    .print("done").
