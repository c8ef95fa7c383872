count(0).
!loop.
+!loop : count(N) & N < 5 <- -+count(N + 1); .print("n ", N); !!loop.
+!loop : count(5) <- .print("finished"); .stopMAS.
