!go.
+!go <-
    if (1 == 1.0) { .print("1 == 1.0") } else { .print("1 \\== 1.0") };
    if (a < b) { .print("a < b") };
    if ("a" < "b") { .print("string a < b") };
    if (f(1) < f(2)) { .print("f(1) < f(2)") };
    if (f(2) < g(1)) { .print("f(2) < g(1)") };
    if ([1,2] < [1,3]) { .print("lists compare") };
    if (10 > 9.5) { .print("10 > 9.5") };
    if (f(X) == f(Y)) { .print("vars equal") } else { .print("vars differ") };
    if (f(X) = f(1) & X == 1) { .print("bound ", X) };
    if (not (2 > 3)) { .print("not 2 > 3") };
    if (3 \== 4) { .print("3 \\== 4") };
    .print(1.0e-5, " ", 123456789012, " ", 1.5e10, " ", -0.5, " ", 2.0 * 3, " ", 7 / 2, " ", 4 / 2);
    .print(1e21, " ", 0.001, " ", 1.0E7, " ", 12345678.9, " ", 100.0);
    .stopMAS.
