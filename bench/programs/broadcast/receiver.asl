// counts the msg(K) it receives; tells the terminator when it has them all.
senders(30).
messages(100).
got(0).

!hello.
+!hello <- .send(terminator, tell, ready).

@msg[atomic]
+msg(K)[source(S)] : got(N) & senders(Ss) & messages(M)
   <- -msg(K)[source(S)];
      -+got(N+1);
      if (N+1 == Ss * M) {
         .send(terminator, tell, finished);
      }.
