item(a, 3). item(b, 1). item(c, 2).
!go.
+!go <-
    for (item(I, N)) { .print(I, "=", N) }
    for (.range(K, 1, 3)) { .print("k ", K) }
    for (.member(X, [x, y]) & .member(Z, [1, 2])) { .print(X, Z) }
    V = 0; -+acc(0);
    while (acc(A) & A < 3) { -+acc(A + 1); .print("acc ", A) }
    if (item(b, M) & M > 5) { .print("big") } elif (item(b, M)) { .print("small ", M) } else { .print("none") }
    .findall(p(N2, I2), item(I2, N2), Pairs); .sort(Pairs, SP); .print(SP);
    .stopMAS.
