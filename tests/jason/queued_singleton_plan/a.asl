// Jason's patterns page: the queued singleton plan; .resume(g(_)) resumes the intentions of the first match only.
!e.
+!e <- for ( .range(I,0,5)) { !!g(I); }; .wait(1500); .stopMAS.
+!g(I) : not .intend(g(_)) <- .print(I); .wait(50); .print(I); !!resume(g(_)).
+!g(I) <- .suspend; !!g(I).
+!resume(G) <- .resume(G).
