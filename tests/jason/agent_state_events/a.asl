!s.
+!s <- .wait(300); .send(b, tell, x); .wait(300); .send(b, achieve, y); .wait(300); .stopMAS.
