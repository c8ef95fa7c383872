!main.
+!main <- !!side; .print("main 1"); .print("main 2"); !sub; .print("main 3").
+!side <- .print("side 1"); .print("side 2").
+!sub <- .print("sub 1").
