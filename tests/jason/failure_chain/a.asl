!top.
+!top <- !mid; .print("top goes on").
-!top[error(E)] <- .print("top failed: ", E); !finish.
+!mid <- !low.
-!mid[error(E), error_msg(M)] <- .print("mid failed: ", E, " / ", M); .fail(error(mid_gave_up), reason(x)).
+!low <- .fail(error(my_error), error_msg("low broke")).
+!finish <- !nothing_here.
-!finish[error(E), code(C)] <- .print("finish: ", E, " ", C); !ctx.
+!ctx : false_belief <- .print("never").
-!ctx[error(E)] <- .print("ctx: ", E); .stopMAS.
