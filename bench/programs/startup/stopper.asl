!stop.
+!stop <- .stopMAS.
