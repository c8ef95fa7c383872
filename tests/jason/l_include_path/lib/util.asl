+!util <- .print("util from lib").
