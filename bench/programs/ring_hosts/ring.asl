// token ring across hosts (docs/performance.md, "Across hosts"): ring1..ringN, one token
// passed H hops with .send(Next, tell, token(K-1)); ring1 times it with the mission clock.
!setup.

+!setup : size(Sz)
   <- .my_name(Me);
      .term2string(Me, S);
      .delete("ring", S, IS);
      .term2string(I, IS);
      Next = (I mod Sz) + 1;
      .concat("ring", Next, NS);
      .term2string(NA, NS);
      +next(NA);
      .send(ring1, tell, ready).

@start[atomic]
+ready[source(_)] : size(Sz) & .count(ready[source(_)], Sz) & not started & next(N) & hops(H)
   <- +started;
      .nano_time(T0); +t0(T0);
      .send(N, tell, token(H)).

+token(0)[source(_)] <- .send(ring1, tell, finished).
+token(K)[source(S)] : next(N) <- -token(K)[source(S)]; .send(N, tell, token(K-1)).

+finished : t0(T0) & hops(H)
   <- .nano_time(T1);
      Ms = (T1 - T0) / 1000000;
      .print("ring: ", H, " hops in ", math.round(Ms), " ms: ", math.round(H * 1000 / Ms), " messages/s, ",
             math.round(Ms * 1000 / H), " us a hop");
      .stopMAS.
