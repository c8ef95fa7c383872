// runs rounds(N) contract nets in sequence, each with every participant.
participants(10).
rounds(10).

!setup.
+!setup : participants(P)
   <- for ( .range(I, 1, P) ) {
         .concat("participant", I, S);
         .term2string(A, S);
         +peer(A);
      };
      .send(manager, tell, ready).

+go[source(manager)] <- !cnp(1).

// all rounds done
+!cnp(R) : rounds(Max) & R > Max <- .send(manager, tell, finished).
// call for proposals
+!cnp(R) <- .findall(A, peer(A), Peers); .send(Peers, tell, cfp(R, task)).

// the last bid: award the cheapest, reject the others
@bid[atomic]
+propose(R, _)[source(_)] : participants(P) & .count(propose(R, _)[source(_)], P) & not awarded(R)
   <- +awarded(R);
      .findall(offer(Price, A), propose(R, Price)[source(A)], Offers);
      .min(Offers, offer(_, Winner));
      .send(Winner, tell, accept_proposal(R));
      .findall(A, propose(R, _)[source(A)] & A \== Winner, Losers);
      .send(Losers, tell, reject_proposal(R));
      .abolish(propose(R, _)).

+inform_done(R)[source(W)]
   <- -inform_done(R)[source(W)];
      -awarded(R);
      !cnp(R+1).
