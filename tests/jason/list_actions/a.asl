!go.
+!go <-
    .reverse([1, 2, 3], R); .print(R);
    .union([1, 3, 2], [2, 4], U); .intersection([1, 2, 3], [3, 2, 5], I); .difference([1, 2, 3], [2], D);
    .print(U, " ", I, " ", D);
    .nth(0, [a, b, c], N0); .nth(2, [a, b, c], La); .length("hello", LS); .length([x, y], LL);
    .print(N0, " ", La, " ", LS, " ", LL);
    .delete(b, [a, b, c, b], Del); .delete(1, [a, b, c], DelI); .print(Del, " ", DelI);
    .max([3, 1, 4], Mx); .min([b, a, c], Mn); .print(Mx, " ", Mn);
    .sort([b, "s", 3, f(x), 1.5, [1], a, Z], S); .print(S);
    .concat([1], [2, 3], [4], C); .print(C);
    .findall(P, .prefix(P, [1, 2]), Ps); .findall(Sf, .suffix(Sf, [1, 2]), Ss); .print(Ps, " ", Ss);
    .findall(Sb, .sublist(Sb, [1, 2]), Sbs); .print(Sbs);
    .member(f(Y), [g(1), f(2), f(3)]); .print("first f ", Y);
    .findall(K, .range(K, 1, 10, 3), Ks); .print(Ks);
    .list([]); .print("empty is a list");
    .stopMAS.
