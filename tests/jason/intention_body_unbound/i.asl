// .intention gives the rest of a plan as the plan has it, not with the values its variables
// have: each variable a fresh unnamed one. So the same step written twice is two different
// terms, and beliefs made of them (free variables) are never merged.
step(Test) :- .intention(_, _, [im(_, _, { Test; _ }, _)|_], current).

!t.

+!t <- X = 5; !show(X, 1 + 2); !show(X, 1 + 2); !show(done, 3); !show(math.abs(-2), .length([1,2])); !show([1+1], f(2*3));
       .count(seen(_), N); .print(N, " steps seen"); .stopMAS.

+!show(A, B) : step(T) <- .print(T, " with ", A, " and ", B); +seen(T).
