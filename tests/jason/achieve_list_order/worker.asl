+!count <- .print(c1); .print(c2); .print(c3); .print(c4); .print(c5); .print(c6); .print(c7).
+!job(N)[source(S)] <- .print("job ", N, " from ", S).
