+!g <- .print(g).
