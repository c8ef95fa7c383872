{ include("util.asl") }

!start.
+!start <- !util.
