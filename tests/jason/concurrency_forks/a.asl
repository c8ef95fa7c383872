// Jason's concurrency page: interleaved intentions, !! and the fork operators |&| and |||.
// Jason's concurrency page: interleaved intentions, !! and the fork operators.
b(a). b(b). b(c).
n(0).
+b(X) <- !say(hello(X), 2).
+!say(M, 0).
+!say(M, N) <- .print(M); !say(M, N-1).
!ga.
+!ga <- .wait(50); !!gb; .print(a1); .wait(50); !gc.
+!gb <- .print(in_gb).
+!gc <- !g1 |&| !g2; .print(after_and); !g3 ||| !g4; .print(after_or); !ge.
+!g1 <- .print(g1a); .print(g1b).
+!g2 <- .print(g2a); .print(g2b).
+!g3 <- .print(g3a); .wait(100); .print(g3b).
+!g4 <- .print(g4a).
+!ge <- .print(x); (.print(a);.print(b)) |&| (.print(c);.print(d)); .print(y); !upd.
+!upd <- !update(1) |&| !update(2); ?vl(V); .print(vl, V); .stopMAS.
vl(0).
@alabel[atomic]
+!update(X) <- -vl(T); +vl(T+X).
