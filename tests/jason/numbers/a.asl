!go.
+!go <-
    .print(10 / 4, " ", 10 div 4, " ", 2 ** 10, " ", 2 ** 0.5, " ", 7 mod -3, " ", -7 mod 3);
    .print(1.0, " ", 3e2, " ", 0.1 + 0.2, " ", 1/3, " ", 100000000 * 100000000, " ", -0.0);
    .print(math.round(-2.5), " ", math.round(2.4), " ", math.abs(-3), " ", 5 - -2, " ", -(3));
    X = 7; Y = X * 2 + 1; .print(Y);
    if (.number(3.5) & .number(3) & not .number("3")) { .print("numbers ok") };
    .stopMAS.
