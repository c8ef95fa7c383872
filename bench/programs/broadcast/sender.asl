// broadcasts msg(1) .. msg(100) once the terminator says go. Other senders'
// messages are kept as beliefs (no plan reacts to them).
messages(100).

!hello.
+!hello <- .send(terminator, tell, ready).

+go[source(terminator)] : messages(M)
   <- for ( .range(K, 1, M) ) {
         .broadcast(tell, msg(K));
      }.
