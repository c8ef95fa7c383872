!s.
+!s <- .print("."); .print("."); .println; .println(x, 1); .send(b, achieve, go); .wait(300); .stopMAS.
