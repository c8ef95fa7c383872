// Jason's patterns page: b suspends itself, a waits for .suspended(b, suspend_ia) and resumes it.
!a.
!b.
+!a <- .print(a); .wait( .suspended(b,suspend_ia) ); .resume(b).
+!b <- .wait(200); .suspend; .print(b); .stopMAS.
