// pings every agent at once and waits for all the pongs.
agents(100000).

!start.
+!start : agents(N) <- +left(N); .broadcast(tell, ping).

@last[atomic]
+!pong : left(1) <- .print("all agents answered"); .stopMAS.
@count[atomic]
+!pong : left(L) <- -+left(L-1).
