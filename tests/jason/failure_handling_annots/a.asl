// Failure handling: error annotations of .fail, arithmetic, test goals and internal actions.
!g1.
!g5.
+!g1 <- !g2; .print("g1 done").
-!g1 <- .print("g1 failed too").
+!g2 <- !g3; .print("never").
-!g2[error(E), code_line(L)] <- .print("g2 failed: ", E, " line ", L); .fail(reason(x)).
+!g3 <- .fail(myerr, detail(3)).
+!g5 <- X = 1; Y = X / 0; .print(Y); ?nothing(Z); .print(Z).
-!g5[error(E), error_msg(M)] <- .print("g5: ", E, " / ", M); !g6.
+!g6 <- .fail(error(custom), error_msg("my message")).
-!g6[error(E), error_msg(M)] <- .print("g6: ", E, " / ", M); !g7.
+!g7 <- X = [1]; .nth(5, X, Y).
-!g7[error(E)] <- .print("g7: ", E); .wait(50); .stopMAS.
