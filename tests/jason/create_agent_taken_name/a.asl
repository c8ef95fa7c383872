// .create_agent with a name already taken: Jason names the new agent bob_1, then bob_2.
!start.
+!start <- .create_agent(bob, "bob.asl"); .wait(100); .create_agent(bob, "bob.asl"); .wait(100);
   .create_agent(bob, "bob.asl"); .wait(300); .stopMAS.
