!outer.
+!outer <- !inner(3).
+!inner(N) <- .intention(Id, State, Stack, current); .length(Stack, Len);
    .print("state ", State, " depth ", Len);
    .current_intention(intention(_, [im(L, T, _, _) | _])); .print("top ", T);
    .intend(outer, I2); .print("intends outer: ", I2);
    .stopMAS.
