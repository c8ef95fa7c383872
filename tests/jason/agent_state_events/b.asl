+jag_sleeping <- .print(sleeping).
+jag_awaking <- .print(awaking).
+x <- .print(got_x).
+!y <- .print(got_y); .wait(100); .print(after_wait).
