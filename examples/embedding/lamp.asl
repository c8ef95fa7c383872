// Switches the lamp of the C++ LampEnvironment and greets through lib.greet.
!start.
+!start
   <- .my_name(Me);
      lib.greet(Me, G);
      .print(G);
      switch(off);
      ?lamp(S);
      .print("the lamp is ", S);
      .stopMAS.
