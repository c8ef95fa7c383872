+!go <- .print(normal).
