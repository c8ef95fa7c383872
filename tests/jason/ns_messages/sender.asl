!go.
+!go <- .wait(200);
        .send(receiver, tell, weather::temp(21));
        .send(receiver, tell, temp(5));
        .send(receiver, achieve, jobs::start(1));
        .wait(300);
        .send(receiver, askOne, weather::temp(_), weather::temp(A));
        .print("answer ", A);
        .send(receiver, untell, weather::temp(21));
        .wait(300);
        .send(receiver, achieve, report);
        .wait(300);
        .stopMAS.
