// Jason's patterns page: b waits for a through goal-state events (^!b[state(pending)]).
!a.
!b.
+!a <- .print(action1); .wait(100); .print(a_done).
+!b <- .print(action2).
^!b[state(pending)]  <- .print("suspending b"); .suspend(b).
^!a[state(finished)] <- .print("resuming b"); .resume(b).
!stop.
+!stop <- .wait(600); .stopMAS.
