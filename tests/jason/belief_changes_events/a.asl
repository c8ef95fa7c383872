temp(20).
!change.
+!change <- -+temp(25); .wait(50); -temp(25); .wait(50); +temp(30); .wait(50); +temp(30); .wait(50); .stopMAS.
+temp(T) : T > 22 <- .print("hot ", T).
+temp(T) <- .print("mild ", T).
-temp(T) <- .print("no longer ", T).
