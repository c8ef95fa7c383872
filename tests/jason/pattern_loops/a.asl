// Jason's patterns page: list iteration by recursion and by for, .range loops, query iteration.
!print([b,a,n,a,n,a]).
+!print([]) <- !p2([b,a,n,a,n,a]).
+!print([Head|Tail]) <- .print(Head); !print(Tail).
+!p2(List) <- for (.member(M,List) & M \== a) { .print(M); }; !loop.
+!loop <- for (.range(I,1,5) & .range(J,1,5) & I > J) { .print(I," ",J); }; !q.
b(10). b(20). p(05). p(15). p(25).
+!q <- for (b(X) & p(Y) & X > Y) { .print(X); }; .stopMAS.
