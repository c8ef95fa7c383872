small(N) :- N < 5.

+!kqml_received(Sender, tell, Rules, _) : .list(Rules)
   <- for (.member(R, Rules)) { +R[source(Sender)]; }
      +>{ small(N) :- N == 7 };
      +{ small(N) :- N == 6 }.

+!report <- .relevant_rules(big(_), B); .print("big: ", B);
      .relevant_rules(small(_), S); .print("small: ", S);
      .findall(X, .member(X, [3, 6, 7, 15, 150]) & big(X), Bigs); .print("bigs ", Bigs);
      .findall(X, .member(X, [3, 6, 7, 15, 150]) & small(X), Smalls); .print("smalls ", Smalls);
      .stopMAS.
