+msg(X)[source(S)] <- .print("got ", X, " from ", S); !clear.
+count(N, W) <- -count(N, Who); .print("removed count ", N, " who=", Who).
+!clear <- -msg(Y)[source(From)]; .print("removed ", Y, " from ", From); .wait(100); .stopMAS.
