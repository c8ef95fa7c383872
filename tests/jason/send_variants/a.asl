!go.
+!go <-
    .wait(100);
    .send([b, c], tell, hello);
    .broadcast(tell, everyone);
    .send(b, achieve, work(1));
    .wait(50);
    .send(b, unachieve, work(1));
    .send(c, askOne, nothing(X), A, 300);
    .print("answer: ", A);
    .send(b, untell, hello);
    .wait(200);
    .stopMAS.
