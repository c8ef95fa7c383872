!hello.
+!hello <- .my_name(N); .print("I am ", N).
