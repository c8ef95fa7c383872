// ~X takes a negated literal whole, annotations too, on either side of =; X[c] takes it without them.
!go.
+!go <- ~X = ~p(1)[a]; .print(X); ~p(2)[b] = ~Y; .print(Y); Z[c] = p(3)[c,d]; .print(Z); .stopMAS.
