// .relevant_rules and .list_rules: rules as terms, in the order of Jason's belief base.
x(V) :- V > 10.
x(V) :- V < 30.
a :- b & c.
b.
p(X,Y) :- Y = X + 1.
y(1) :- 1 < 2.
!g.
+!g <- .list_rules; .relevant_rules(x(_), L); .print(L);
       .relevant_rules(x(5), L2); .print(L2);
       .relevant_rules(_, All); .print(All);
       +{q(Z) :- Z > 1 & b}; .relevant_rules(q(_), Q); .length(Q, NQ); .print(NQ); if (q(5)) { .print(q5) };
       .relevant_rules(nothing, N); .print(N);
       .relevant_rules(x(_)[source(self)], S); .print(S);
       .relevant_rules(x(_)[source(bob)], S2); .print(S2);
       .stopMAS.
