// Plan terms unify by structure: labels, triggers, contexts and bodies.
b(10).
!start.

@test[kk, level(2)] +!g1 : b(10) <- ?b(X); .print(X); !g(X); +done(X).
+!g(X) <- .print(ok, X).

+!start <-
   .relevant_plans({+!g1}, [Plan|_]);
   Plan =.. [L, T, C, B];
   .print("label ", L);
   .print("trigger ", T);
   .print("context ", C);
   L =.. [F, Args, Annots];
   .print("functor ", F, " annots ", Annots);
   if (C) { .print("context holds") };
   !show_run(B);
   P = {@lab[a] +!foo(Y) : Y > 3 <- .print(Y); !bar};
   .print(P);
   P = {@LL +!TT : CC <- BB};
   .print(LL, " | ", TT, " | ", CC, " | ", BB);
   if (P = {@other +!foo(_)}) { .print(wrong) } else { .print("other label does not unify") };
   if ({+!a} = {+!a}) { .print("triggers unify") };
   if ({+!a} \== {-!a}) { .print("+!a and -!a differ") };
   if ({ a; b } = {H1; R1}) { .print("head ", H1, " rest ", R1) };
   if ({ a } = {H2; R2}) { .print("head ", H2, " rest ", R2) };
   Z = 5;
   Q = {+!q(Z) : Z > 1 <- .print(Z)};
   .print(Q);
   .add_plan(Q);
   !q(5);
   .relevant_plans({+!q(_)}, [Added], [AddedLabel]);
   .print("added label ", AddedLabel);
   .remove_plan(Added);
   .relevant_plans({+!q(_)}, After);
   .print("after remove ", After);
   .stopMAS.

+!show_run({})     <- .print("end of execution").
+!show_run({H; R}) <- .print("command ", H); H; !show_run(R).
