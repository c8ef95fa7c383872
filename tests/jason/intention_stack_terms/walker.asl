// Intention stacks as .intention(Id, State, Stack, current) gives them (Jason's
// IntendedMeans.getAsTerm): each im(Label, Trigger, Body, Unifier) with the trigger in the
// current bindings, the rest of the body as written (its variables fresh, the unifier not
// applied) and the unifier as map(_, Value) pairs in the order of Jason's HashMap; the goal
// a -!g plan handles shows what that plan's trigger bound.
!start.

+!start <- !climb(Height, Rope); .print("climbed ", Height); !grow(_); !bind(_); !timed; .stopMAS.

+!climb(H, R) <- !step(H, 1); .print(after_step).
+!step(Where, N) <- M = N + 1; Label = top; .fail.
-!climb(broken, Why)[error(Err), error_msg(Msg), code(C), code_line(L)]
   <- .print("failed ", Err, " at line ", L, " in ", C);
      .intention(_, _, [im(_, Top, TopBody, _) | Below], current);
      .print(Top);
      .print("   ", TopBody);
      !show(Below).

+!grow(Size) <- Size = big; .intention(_, _, [im(_, T, _, _) | _], current); .print(T).

+!bind(Free) <- Alpha = 1; Zed = f(Q); Beta = "two"; Count = 3; Gamma = [a];
      .intention(_, _, [im(_, Trigger, Body, Unifier) | _], current);
      .print(Trigger, " ", Body);
      !print_unifier(Unifier).
+!print_unifier(U) <- .print(U).

+!timed <- !!sleeper; .wait(50);
      for (.intention(Id, waiting[reason(R)], _) ) { .print("waiting ", Id, " ", R); }.
+!sleeper <- .wait(300.75).

+!show([]).
+!show([im(Label, Trigger, Body, Unifier) | Rest])
   <- .print(Trigger);
      .print("   ", Body, " ", Unifier);
      !show(Rest).
