// Strong negation and rules: ~p is a belief of its own, not p the closed world's; ~B as a query lists the negated beliefs.
~raining.
sunny :- not raining & ~raining.
likes(bob, X) :- fruit(X) & not ~sweet(X).
fruit(apple). fruit(lemon). ~sweet(lemon).
!go.
+!go <- if (sunny) { .print(sunny) };
   .findall(X, likes(bob, X), L); .print(L);
   -~raining; +raining; if (not sunny) { .print(not_sunny) };
   .count(fruit(_), N); .print(N);
   .setof(F, fruit(F) | ~sweet(F), S); .print(S);
   .findall(B, ~B, Neg); .print(Neg);
   +~sweet(apple); .findall(X2, likes(bob, X2), L2); .print(L2);
   .stopMAS.
+raining <- .print("it rains").
-~raining <- .print("no longer not raining").
+~sweet(X) <- .print("not sweet: ", X).
