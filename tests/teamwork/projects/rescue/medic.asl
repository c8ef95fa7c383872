// One agent with every requirement of plan p: recognition finds nothing missing.
available_requirements([r1, r2]).
{ include("rescuer_base.asl") }
+!perform(rescue, a2, I, attended(Me)) <- .my_name(Me); .wait(50); .print("attended ", I).
