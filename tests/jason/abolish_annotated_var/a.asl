// .abolish(_[source(ag2)]) removes every belief from ag2; .count(_[source(ag2)], N) counts them.
!go.
+!go <- +c(a,b)[source(ag1)]; +c(a,c)[source(ag2)]; +d(1)[source(ag2)]; +e;
   .count(_[source(ag2)], N1); .print(N1);
   .abolish(_[source(ag2)]);
   .count(_[source(ag2)], N2); .print(N2);
   .findall(X, X[source(ag1)], L); .print(L);
   .stopMAS.
