// .succeed_goal and .fail_goal on goals with goal conditions (<:), waiting or running.
!g.
+!g <- !w; .print(after_w); !f; .print(after_f); !c(1); .print(after_c).
+!w <: false <- .print(w_body).
+!f <: false <- .print(f_body).
-!f <- .print(f_failed).
+!c(N) <: done(N) <- .print(c_body); .wait(1000); .print(never).
-!c(N) <- .print(c_failed).
!driver.
+!driver <- .wait(100); .succeed_goal(w); .wait(100); .fail_goal(f); .wait(100);
            +done(2); .wait(50); .print(still); .fail_goal(c(_)); .wait(100); .stopMAS.
