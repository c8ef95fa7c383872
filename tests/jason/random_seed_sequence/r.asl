// After .set_random_seed(S), .random and math.random draw java.util.Random's numbers for S:
// the same seed gives the same sequence, .random(List, X) picks with nextInt, and a
// .shuffle does not take numbers from that sequence.
!draw.

+!draw <-
    .set_random_seed(20);
    A = math.random(10); .random(B); .random(C);
    .print(math.round(A * 1000), " ", math.round(B * 1000), " ", math.round(C * 1000));
    .set_random_seed(20);
    D = math.random(10);
    .print(D == A);
    .set_random_seed(-7);
    .findall(P, .random([a,b,c,d,e,f,g], P, 12), Picks); .print(Picks);
    .findall(N, .random(N, 4) , Ns);
    for (.member(N, Ns)) { .print(math.floor(N * 1000000)) };
    .set_random_seed(123456789012);
    .shuffle([1,2,3,4,5], _);
    .random(E); .print(math.floor(E * 1000000));
    .set_random_seed(2.9);
    .random(F); .set_random_seed(2); .random(G); .print(F == G);
    .stopMAS.
