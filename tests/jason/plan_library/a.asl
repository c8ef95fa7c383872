@first +!g(X) : X > 10 <- .print("big ", X).
@second +!g(X) <- .print("any ", X).
@fourth +!k <- .print("k").
!go.
+!go <-
    !g(20); !g(1);
    .add_plan({@third +!g(X) : X == 0 <- .print("zero")}, self, begin);
    !g(0);
    .relevant_plans({+!g(_)}, _, Labels); .print(Labels);
    .remove_plan(first);
    !g(20);
    .plan_label(P, fourth); .print(P);
    .add_plan("+!h <- .print(\"from string\").");
    !h;
    .stopMAS.
