// A belief with free variables is always a new belief (Jason renames its variables apart
// when it adds it): +b(X, 1) twice gives two, each with its own event; a ground one is merged.
!s.

+!s <- +b(X, 1); +b(X, 1); .count(b(_, _), N1); .print("b: ", N1);
       +c(_, 1); +c(_, 1); .count(c(_, _), N2); .print("c: ", N2);
       for (.range(I, 1, 3)) { +d(_, 1); +e(Z, 1) };
       .count(d(_, _), N3); .count(e(_, _), N4); .print("d: ", N3, " e: ", N4);
       +f(A, A); +f(A, B); .count(f(_, _), N5); .print("f: ", N5);
       !g(1); !g(2); .count(h(_, _), N6); .print("h: ", N6);
       +k(1); +k(1); .count(k(_), N7); .print("k: ", N7);
       -b(_, 1); .count(b(_, _), N8); .print("b after one removal: ", N8);
       .stopMAS.

+!g(K) <- +h(_, 1); +h(W, 1).
+b(_, V) <- .print("added b ", V).
