// An arithmetic function in a goal's argument is evaluated once, when the goal is posted:
// the random numbers that follow are the seed's next ones, as in Jason.
!start.
+!start <- .set_random_seed(7); !g(math.random(10)); X = math.random(10); .print(x, X);
   +b(math.random(10)); ?b(B); .print(b, B); .print(math.random(10));
   !h(math.random(10) + 1, Y); .print(y, Y); .print(math.random(10));
   .stopMAS.
+!g(N) <- .print(g, N).
+!h(N, N) <- .print(h, N).
