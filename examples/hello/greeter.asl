// Each greeter says hello to the other agents; the last greeting ends the MAS.
!start.

+!start : .my_name(alice) <- .broadcast(tell, hello).
+!start.

+hello[source(A)] : .my_name(Me) <- .print("hello from ", A); .send(A, tell, hi(Me)).
+hi(B)[source(B)] <- .print(B, " answered"); .stopMAS.
