// benchmark 9 (reaction latency): the agent bound to the timing robot beeps at every
// bump; bench/latency/nxt_latency times BUMP -> CMD BEEP on the socket. It stops the
// MAS after events(N) bumps (scripts/bench writes N).
events(10000).
bumps(0).

+bump : bumps(B) & events(E) & B + 1 < E <- -+bumps(B + 1); beep.
+bump : bumps(B) & events(E) & B + 1 >= E
   <- beep;
      .print("reacted to ", E, " bumps");
      .stopMAS.
