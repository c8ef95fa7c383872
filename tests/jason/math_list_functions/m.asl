!go.
+!go <-
    L = [5, 32, 30, 7];
    .print(math.max(L), " ", math.min(L), " ", math.sum(L), " ", math.mean(L));
    .print(math.median(L), " ", math.std_dev([2,4,4,4,5,5,7,9]));
    .print(math.max(3, 9), " ", math.abs(-2.5), " ", math.sqrt(16), " ", math.ceil(1.2), " ", math.floor(-1.2));
    .print(math.round(2.5), " ", math.log(1), " ", math.e > 2.7, " ", math.pi < 3.2);
    X = .length([a,b,c]) + 1;
    .print("length+1 = ", X);
    .count(p(_), C0);
    +p(1); +p(2);
    Y = .count(p(_)) * 10;
    .print("count*10 = ", Y, " (before ", C0, ")");
    .stopMAS.
