// Jason's patterns page: a singleton plan (not .intend(g(_))) lets one of six intentions run.
e.
+e <- for ( .range(I,0,5) ) { !!g(I); }; .wait(500); .stopMAS.
+!g(I) : not .intend(g(_)) <- .wait(200); .print(I).
+!g(I).
