!go.
+!go <- ?where(X); .print("where ", X); .stopMAS.
+?where(X) <- .print("trying"); .fail.
-?where(X) <- .print("test goal failed, recovering").
-!go[error(E)] <- .print("go failed: ", E); .stopMAS.
