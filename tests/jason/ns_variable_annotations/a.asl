// NS::p(X)[source(A)] with NS bound enumerates every source of the belief, as ns::p does
// (Jason's contract-net-protocol-module collects its offers so).
!start.
+!start
   <- +hall::propose(375)[source(b1)];
      +hall::propose(375)[source(b2)];
      .findall(offer(O, A), hall::propose(O)[source(A)], L1);
      .print(L1);
      N = hall;
      .findall(offer(O2, A2), N::propose(O2)[source(A2)], L2);
      .print(L2);
      .count(N::propose(_)[source(_)], C);
      .print(C);
      .stopMAS.
