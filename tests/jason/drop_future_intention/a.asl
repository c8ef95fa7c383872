!s.
!k.
+!k <- .wait(100); !go(1); .print(k_done).
+!go(X) <- .print(go(X)).
+!s <- .wait(20); .drop_future_intention(go(_)); .wait(300); .print(s_done); .stopMAS.
