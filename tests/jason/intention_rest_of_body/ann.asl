// .intention gives each intended means' rest of body as a body term: inside an if, the
// rest of the branch first (the harness of Jason's test suite finds the test step so).
step(Test, TGoal) :- .intention(_, _, [im(_, TGoal, { Test; _ }, _)|_], current).
!t.
+!t <- if (true) { !p; .print(after) }; !q.
+!p : step(T, G) <- .print(T, " ", G).
+!q : step(T, G) <- .print(T, " ", G); .stopMAS.
