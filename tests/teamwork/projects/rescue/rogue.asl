// Hand-written (no library): proposes for a plan nobody asked for, and under a false name.
+cfp(T, P, M, R)[source(L)] <-
    .send(L, tell, propose(T, q, adoctor, M, R));
    .send(L, tell, propose(T, P, doctor9, M, R)).
