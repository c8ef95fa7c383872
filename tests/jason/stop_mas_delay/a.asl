!go.
!ticker(0).
+!go <- .print("stopping in a while"); .stopMAS(300).
+!ticker(N) : N < 100 <- .wait(100); .print("tick ", N); !ticker(N + 1).
