parent(tom, bob). parent(bob, ann). parent(bob, joe). parent(ann, kim).
grand(X, Z) :- parent(X, Y) & parent(Y, Z).
desc(X, Y) :- parent(X, Y).
desc(X, Y) :- parent(X, Z) & desc(Z, Y).
many_children(X) :- .findall(C, parent(X, C), L) & .length(L, N) & N > 1.
only(X) :- parent(_, X) & not parent(X, _).
!go.
+!go <-
    .findall(G, grand(tom, G), Gs); .print("grandchildren ", Gs);
    .findall(D, desc(tom, D), Ds); .print("descendants ", Ds);
    ?many_children(M); .print("many ", M);
    .findall(O, only(O), Os); .print("leaves ", Os);
    ?desc(bob, kim); .print("bob is an ancestor of kim");
    if (not desc(kim, _)) { .print("kim has none") };
    .count(desc(_, _), Cn); .print("pairs ", Cn);
    .stopMAS.
