// Internal actions of Jason's stdlib as their javadoc shows them.
// Internal actions of Jason's stdlib, each as its javadoc shows it.
b(1). b(2).
r(X) :- b(X) & X > 1.
!go.
+!go <-
   .add_annot(a, source(jomi), B1); .print(B1);
   if (.add_annot(a, source(jomi), b[jomi])) { .print(yes) } else { .print(no) };
   .add_annot([a1, a2], source(jomi), B2); .print(B2);
   .add_nested_source(a, jomi, N1); .print(N1);
   .add_nested_source([a1, a2], jomi, N2); .print(N2);
   .add_nested_source(a[source(bob)], jomi, N3); .print(N3);
   .asserta(b(0)); .assertz(b(3)); .findall(X, b(X), L); .print(L);
   .copy_term(f(X1, Y1, X1), C); .print(C);
   if (.empty([])) { .print(e1) }; if (not .empty([a,b])) { .print(e2) }; if (not .empty("a")) { .print(e3) };
   .eval(E1, true | false); .print(E1);
   .eval(E2, 3 < 5 & not b(9)); .print(E2);
   .remove_source_annot(p[source(self), x], R1); .print(R1);
   .rename_apart(b(X2, Y2, a), R2); .print(R2);
   .replace("banana", "an", "AN", S1); .print(S1);
   .printf("Value %08.0f%n", 461012);
   .printf("Value %10.3f", 3.14159);
   .puts("Hello #{B1} and #{L}");
   .stopMAS.
+!later(N) <- .print(later, N).
