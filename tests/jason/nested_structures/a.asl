!go.
+!go <-
    X = pos(1, [a, b, f(c, [d])], "s");
    X = pos(A, [_, B | Rest], S);
    .print(A, " ", B, " ", Rest, " ", S);
    X =.. L; .print(L);
    Y =.. [g, [1, 2], []]; .print(Y);
    Z = [1, [2, [3, [4]]]]; .print(Z);
    .length(Z, Len); .print(Len);
    W = ~neg(1); .print(W);
    .stopMAS.
