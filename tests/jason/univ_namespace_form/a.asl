!go.
+!go <-
    p(1)[x] =.. L4; .print(L4);
    p(1)[x] =.. [F, A, N]; .print(F, " ", A, " ", N);
    ~q(2) =.. L5; .print(L5);
    T =.. [default, r, [1], [y]]; .print(T);
    T2 =.. ["s", [a]]; .print(T2);
    T3 =.. [~neg, [1]]; .print(T3);
    T4 =.. [k]; .print(T4);
    ok =.. LA; .print(LA);
    .stopMAS.
