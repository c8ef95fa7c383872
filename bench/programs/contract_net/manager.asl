// barrier: go once the 10 participants and 100 initiators are up; stop once
// every initiator has finished its rounds.
agents(110).
initiators(100).

@go[atomic]
+ready[source(_)] : agents(A) & .count(ready[source(_)], A) & not started
   <- +started;
      .broadcast(tell, go).

@fin[atomic]
+finished[source(_)] : initiators(N) & .count(finished[source(_)], N) & not stopping
   <- +stopping;
      .print("all ", N, " initiators finished");
      .stopMAS.
