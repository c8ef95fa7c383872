!go.
+!go <-
    .wait(100);
    .send(alice, askOne, fullname, F);
    .print("fullname: ", F);
    .send(alice, askOne, age(A), Ans);
    .print("age: ", A, " ", Ans);
    .stopMAS.
