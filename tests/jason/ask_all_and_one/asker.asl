!ask.
+!ask <-
    .wait(100);
    .send(knower, askAll, price(_, _), L);
    .print("all: ", L);
    .send(knower, askOne, price(pear, P), A);
    .print("one: ", A, " ", P);
    .send(knower, askOne, price(kiwi, _), N);
    .print("none: ", N);
    .send(knower, tell, price(fig, 7));
    .send(knower, askAll, price(F, 7), L2);
    .print("sevens: ", L2);
    .wait(100);
    .stopMAS.
