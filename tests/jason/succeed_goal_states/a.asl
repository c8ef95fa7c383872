// .succeed_goal of a goal not started yet (an event) and of a running one: ^!g[state(S)]
// sees it achieved and finished.
!t.
+!t <- .add_plan({ +!go(X,Y) <- .wait(200) }, self, begin);
       !!go(1,3); .succeed_goal(go(1,3)); .wait(100);
       if (.desire(go(1,3))) { .print(still) } else { .print(gone) };
       .wait(100); ?state(S); .print(S);
       !!run(1); .wait(50); .succeed_goal(run(_)); .wait(50);
       .findall(R, run_state(R), L); .print(L); .stopMAS.
^!go(X,Y)[state(S)] <- +state(S).
+!run(X) <- .wait(1000); .print(never).
^!run(X)[state(S)] <- +run_state(S).
