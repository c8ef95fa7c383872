// Jason's annotations page: unification of annotations, tails, rules and plan triggers.
!go.
r[a] :- true.
+!go <-
   if (p(t) = p(t)[a1]) { .print(1, yes) } else { .print(1, no) };
   if (p(t)[a1] = p(t)) { .print(2, yes) } else { .print(2, no) };
   if (p(t)[a2] = p(t)[a1,a2,a3]) { .print(3, yes) } else { .print(3, no) };
   p[a2|T] = p[a1,a2,a3]; .print(4, T);
   p[a1,a2,a3] = p[a1,a4|T2]; .print(5, T2);
   X = p[b,c,10,b]; .print(6, X);
   if (r) { .print(7, yes) } else { .print(7, no) };
   if (r[a]) { .print(8, yes) } else { .print(8, no) };
   if (r[a,b]) { .print(9, yes) } else { .print(9, no) };
   !g[a]; !g[a,b]; !g;
   X1 = p[c1]; Y1 = p[c1,d1]; if (X1[e] = Y1[e]) { .print(10, yes) } else { .print(10, no) };
   .stopMAS.
+!g[a,b] <- .print(g, "[a,b]").
+!g[a] <- .print(g, "[a]").
+!g <- .print(g, none).
