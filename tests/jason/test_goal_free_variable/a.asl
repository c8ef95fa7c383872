// A test goal of a free variable, ?E or ?~E, is an error (the variable must be ground), while
// the same variable as a formula elsewhere (.findall, if) stands for any belief.
~p(1).
q(3).
!start.
+!start <- .findall(Y, ~Y, L); .print(L); !t1; !t2; !t3; !t4; !t5.
+!t1 <- ?E; .print("E=", E).
-!t1[error(Err), error_msg(M), code_line(CL)] <- .print("t1 failed ", Err, " |", M, "| ", CL).
+!t2 <- ?~E; .print("E=", E).
-!t2[error(Err), error_msg(M)] <- .print("t2 failed ", Err, " |", M, "|").
+!t3 <- E = p(1); ?~E; .print("bound ", E).
+!t4 <- if (~E) { .print("if ", E) }.
+!t5 <- E; .print("E=", E).
-!t5[error(Err), error_msg(M)] <- .print("t5 failed ", Err, " |", M, "|"); !t6.
+!t6 <- D = 3; D.
-!t6[error(Err), error_msg(M)] <- .print("t6 failed ", Err, " |", M, "|"); .stopMAS.
