// A doctor whose bid for a patient is its distance, given as dist(K, D) beliefs.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
available_requirements([r2]).
bid(rescue, a2, injured(K), D) :- dist(K, D).
+!perform(rescue, a2, I, attended(Me)) <- .my_name(Me); .wait(50); .print("attended ", I).
