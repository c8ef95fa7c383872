// Prints which implementation of its helpers the library chose, its real-time floor in
// mission ms, and a cover with the policy cheapest (the same either way).
{ include("teamwork.asl") }
!go.
+!go <-
    !tw_init; ?tw_impl(X); ?tw_floor_ms(F);
    !tw_cover([r1], [[a, [r1], 4], [b, [r1], 1]], cheapest, T);
    .print("impl ", X, " floor ", F, " cover ", T).
