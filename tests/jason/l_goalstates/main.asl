!start.

+!start <- .print("start"); !g(1); .print("after g"); !f; .print("after f"); !h; .print("end"); !!m; !n.
+!g(X) <- .print("in g ", X); !k.
+!k <- .print("in k").
+!f <- .print("in f"); .fail.
-!f <- .print("handling f").
+!h <- .print("in h"); .wait(50); .print("h done").
+!m <- .print("in m"); .wait(100); .print("m not done").
+!n <- .drop_desire(m); .print("dropped m").

^!G[state(S)] : S \== pending <- .print("state ", G, " ", S).
^!G[state(pending)[reason(R)]] <- .print("pending ", G, " reason '", R, "'").
