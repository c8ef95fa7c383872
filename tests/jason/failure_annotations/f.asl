!a.
!b.
!c.
+!a <- X = 1; Y = X / 0; .print(Y).
-!a[error(E), error_msg(M), code_line(L), code_src(S)] <- .print("a: ", E, " at ", L, " in ", S); .print(M).
+!b <- .nth(5, [a], x).
-!b[error(E), error_msg(M), code(C)] <- .print("b: ", E, " ", C); .print(M).
+!c <- !d.
-!c[error(E)] <- .print("c: ", E); .wait(100); .stopMAS.
