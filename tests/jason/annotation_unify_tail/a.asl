!go.
+!go <-
    +p(1)[a, b];
    +p(1)[c];
    ?p(1)[A]; .print("one annotation: ", A);
    .findall(As, p(1)[As], All); .print("each: ", All);
    ?p(X); .print("p ", X);
    -p(1)[a];
    .findall(q, p(1)[a], La); .print("with a: ", La);
    .findall(q, p(1)[b], Lb); .print("with b: ", Lb);
    if (p(1)[b, c]) { .print("b and c") };
    if (not p(1)[a]) { .print("no a") };
    T = t(1)[x, y]; T = t(1)[Z | R]; .print("head ", Z, " rest ", R);
    +q(2)[source(other)]; ?q(2)[source(S)]; .print("source ", S);
    .stopMAS.
