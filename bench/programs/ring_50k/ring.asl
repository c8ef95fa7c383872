// token ring at 50000 agents (issue 18: the per-hop cost flat from 500 to 100,000 agents):
// the tell ring's hop (a belief from a message, a +token event, -token, a .send), with a
// barrier that counts the ready agents in one belief, since the 500-agent ring's
// .count(ready[source(_)], Sz) is quadratic in the agents.
size(50000).
hops(500000).
ready_count(0).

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
      .send(ring1, achieve, ready).   // barrier: ring1 starts once every agent knows its successor

@count[atomic]
+!ready : ready_count(C) & size(Sz) & C + 1 < Sz <- -+ready_count(C + 1).
@start[atomic]
+!ready : size(Sz) & next(N) & hops(H)
   <- .print("all ", Sz, " agents ready, telling token(", H, ") to ", N);
      .send(N, tell, token(H)).

+token(0)[source(S)] <- .print("token reached 0"); .stopMAS.
+token(K)[source(S)] : next(N) <- -token(K)[source(S)]; .send(N, tell, token(K-1)).
