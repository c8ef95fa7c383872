// Jason's performatives page: tell, untell, achieve, signal, askOne, askAll, tellHow, askHow.
w(1). w(2). w(3).
+v(X)[source(S)] <- .print("told v ", X, " by ", S).
-v(X)[source(S)] <- .print("untold v ", X, " by ", S).
+!g(X)[source(S)] <- .print("achieve g ", X, " for ", S).
+hi[source(S)] <- .print("signal hi from ", S).
-!start[error(E)] <- .print("no start plan: ", E).
