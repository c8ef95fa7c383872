!tell.
+!tell <- .send(a, tell, msg(hello)); .send(a, tell, count(1, b)).
