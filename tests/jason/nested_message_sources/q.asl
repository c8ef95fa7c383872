!go.
+!go <- .wait(200);
  .send(r, askOne, w(1,_)); .wait(200);
  .send(r, askOne, fullname, A); .print("fullname ", A);
  .send(r, askOne, v(X), A2); .print("one ", A2);
  .send(r, tell, t(1)[source(z)]); .send(r, achieve, g[source(y)]);
  .send(q, tell, self_fact); .send(q, achieve, self_goal);
  .wait(300);
  .send(r, askAll, t(_), L); .print("all ", L);
  .stopMAS.
+w(X,Y)[source(S)] <- .print("async w ", X, " ", Y, " src ", S).
+self_fact[source(S)] <- .print("self_fact from ", S).
+!self_goal[source(S)] <- .print("self_goal from ", S).
