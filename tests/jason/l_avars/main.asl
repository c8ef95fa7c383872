b(1)[x, y].
c[src(a)].
~d(2)[k].

!start.

+!start <-
  ?b(1)[x];
  X[x] = b(1)[x, y, z];
  .print("bound ", X);
  Y = b(2);
  Z = Y[w];
  .print("with annots ", Z);
  _[code_line(L)] = l[code_line(7), code_src("f")];
  .print("line ", L);
  if (W[a] = p[b]) { .print("wrong ", W) } else { .print("no subset") };
  V[A|R] = q(1)[m, n];
  .print(V, " ", A, " ", R);
  ~N = ~d(2);
  .print("neg ", N);
  if (~M = e) { .print("wrong ", M) } else { .print("not negated") };
  P = ~d(3);
  .print("P ", P);
  for (c[src(S)]) { .print("src ", S) };
  U = f(1);
  Q = ~U[t];
  .print("Q ", Q);
  !g(1)[h];
  !other;
  !fails(3);
  .print("done").

+!X[h] <- .print("var trigger ", X).
+!X : X = other <- .print("var trigger plain ", X).
+!fails(N) <- .fail.
-!P[error(E)] <- .print("failed ", P, " error ", E).
