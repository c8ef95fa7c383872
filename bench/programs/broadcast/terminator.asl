// barrier: go once all 60 senders and receivers are up; stop once all 30
// receivers have every message.
agents(60).
receivers(30).

@go[atomic]
+ready[source(_)] : agents(A) & .count(ready[source(_)], A) & not started
   <- +started;
      .broadcast(tell, go).

@fin[atomic]
+finished[source(_)] : receivers(R) & .count(finished[source(_)], R) & not stopping
   <- +stopping;
      .print("all ", R, " receivers have every message");
      .stopMAS.
