// User-defined arithmetic functions: a rule whose last argument is the result.
{ register_function("my.twice", 1, "twice") }
{ register_function("my.f", 1, "r") }
{ register_function("my.k", 0, "konst") }
{ register_function("my.dist", 2, "dist") }
twice(X, Y) :- Y = X * 2.
r(1, 5).
konst(7).
dist(p(X1, Y1), p(X2, Y2), D) :- D = math.abs(X1 - X2) + math.abs(Y1 - Y2).
v(10).
near(P) :- my.dist(P, p(0, 0)) < 3.
!g.
+!g <- X = my.twice(4) + 1; .print(X); ?v(my.twice(5)); .print(ok);
       Y = my.f(1) * my.k; .print(Y);
       .print(my.twice(1.5));
       if (my.twice(2) > 3) { .print(bigger) };
       .print(my.dist(p(1, 2), p(4, 0)));
       if (near(p(1, 1))) { .print("near 1,1") };
       if (not near(p(2, 2))) { .print("not near 2,2") };
       .stopMAS.
