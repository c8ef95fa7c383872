@lm +!g <- .print("module g").
@lm2[atomic] +!g <- .print("module g, second").
