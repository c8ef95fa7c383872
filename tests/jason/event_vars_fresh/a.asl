// The free variables of a goal or test goal an agent posts are fresh unnamed variables in
// the event (Jason's prepareBodyForEvent), so the plan that gets them prints _N, not the
// caller's names; bindings still flow back to the caller.
!start.
+!start <- X = f(Left, _, Right); !show(X); !!show(g(Later));
      ?answer(A, B); .print("answer ", A, " ", B);
      !fill(Y); .print("filled ", Y);
      .wait(100); .stopMAS.
+!show(T) <- .print("show ", T).
+?answer(V, W) <- .print("asked ", V, " ", W); V = 1.
+!fill(Z) <- .print("fill ", Z); Z = full.
