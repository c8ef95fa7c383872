// Plan labels with annotations, plan terms with variable labels, .plan_label and plan
// terms built from their parts.
!start.

@first[level(1), kind(test)] +!one <- .print(one).
@[atomic, kind(test)] +!two <- .print(two).
+!three <- .print(three).

+!start <-
   .relevant_plans({+!_}, _, Labels);
   for (.member(L[kind(test)], Labels)) {
      .findall(T, .relevant_plans({+!_}, Ps) & .member(P, Ps) & P = {@L2 +!T : C <- B} & L = L2, Goals);
      .print("test plan ", L, " for ", Goals);
   };
   .plan_label(P1, first);
   P1 = {@Lab +!G : Ctx <- Bd};
   .print("first is ", Lab, " for ", G, " body ", Bd);
   P2 =.. [made[by(me)], {+!four}, true, {.print(four)}];
   .print(P2);
   .add_plan(P2);
   !four;
   .plan_label(P4, made);
   .print(P4);
   .remove_plan(made);
   .relevant_plans({+!four}, After);
   .print("after removing made: ", After);
   .add_plan({@v +!five(X) : X > 2 <- .print(five, X)});
   !five(3);
   .stopMAS.
