!start.
+!start <- .wait(300); .send(m, achieve, gg); .send(m, askOne, fullname, X3); .print(X3); .stopMAS.
