!s.
+!s <- .wait(200); .send(a, tell, tick(5)); .wait(200); .send(a, tell, tick(7)).
