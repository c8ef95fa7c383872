// bids a deterministic price for every call for proposals; does the task when
// awarded.
!setup.
+!setup
   <- .my_name(Me);
      .term2string(Me, S);
      .delete("participant", S, IS);
      .term2string(I, IS);
      +me(I);
      .send(manager, tell, ready).

+cfp(R, T)[source(A)] : me(I)
   <- -cfp(R, T)[source(A)];
      Price = ((I * 7 + R * 13) mod 10) + I / 100;
      .send(A, tell, propose(R, Price)).

+accept_proposal(R)[source(A)]
   <- -accept_proposal(R)[source(A)];
      .send(A, tell, inform_done(R)).

+reject_proposal(R)[source(A)] <- -reject_proposal(R)[source(A)].
