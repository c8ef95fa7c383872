// busy token ring, small CI-friendly variant of bench/programs/busy_ring: 500
// agents, 50 tokens injected at evenly spaced agents, each token passed 5,000
// hops (250,000 messages); the last token to reach 0 stops the system.
size(500).
tokens(50).
hops(5000).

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
+ready[source(_)] : size(Sz) & .count(ready[source(_)], Sz) & not started & tokens(T) & hops(H)
   <- +started;
      +remaining(T);
      for ( .range(K, 0, T-1) ) {
         Target = (K * (Sz div T)) + 1;
         .concat("ring", Target, TS);
         .term2string(TA, TS);
         .send(TA, achieve, token(H));
      }.

+!token(0) <- .send(ring1, achieve, done).
+!token(K) : next(N) <- .send(N, achieve, token(K-1)).

@done[atomic]
+!done : remaining(1) <- .print("all tokens reached 0"); .stopMAS.
@done2[atomic]
+!done : remaining(R) <- -+remaining(R-1).
