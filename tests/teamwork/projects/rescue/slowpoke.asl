// Hand-written (no library): proposes r2 for the call, but only after the deadline.
+cfp(T, P, M, R)[source(L)] <- .wait(1500); .print("proposing late"); .send(L, tell, propose(T, P, slowpoke, M, R)).
