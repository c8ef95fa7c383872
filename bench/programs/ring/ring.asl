// token ring, tell variant: each hop is a belief addition from a message, a
// +token event, a plan that removes the belief and tells the successor.
size(500).
hops(500000).

!setup.

// compute my successor from my name (ringK)
+!setup : size(Sz)
   <- .my_name(Me);
      .term2string(Me, S);
      .delete("ring", S, IS);
      .term2string(I, IS);
      Next = (I mod Sz) + 1;
      .concat("ring", Next, NS);
      .term2string(NA, NS);
      +next(NA);
      .send(ring1, tell, ready).   // barrier: ring1 starts once every agent knows its successor

@start[atomic]
+ready[source(_)] : size(Sz) & .count(ready[source(_)], Sz) & not started & next(N) & hops(H)
   <- +started;
      .print("all ", Sz, " agents ready, telling token(", H, ") to ", N);
      .send(N, tell, token(H)).

+token(0)[source(S)] <- .print("token reached 0"); .stopMAS.
+token(K)[source(S)] : next(N) <- -token(K)[source(S)]; .send(N, tell, token(K-1)).
