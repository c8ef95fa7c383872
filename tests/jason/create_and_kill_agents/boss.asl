!start.
+!start <-
    .create_agent(w1, "worker.asl");
    .create_agent(w2, "worker.asl", [beliefs("id(2)")]);
    .wait(200);
    .all_names(L); .sort(L, S);
    .print("agents: ", S);
    .send(w2, askOne, id(I), R);
    .print("w2 says ", R);
    .kill_agent(w1);
    .wait(200);
    .all_names(L2); .sort(L2, S2);
    .print("agents: ", S2);
    .stopMAS.
