!g1.
!g2.
+!g1 <- +b(1); .print("g1 added b(1)"); +b(2); .print("g1 end").
+!g2 <- .print("g2 a"); .print("g2 b").
+b(X) <- .print("saw b(", X, ")").
