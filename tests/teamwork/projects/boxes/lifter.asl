// A lifter of the counts' tests: one arm.
{ include("teamwork.asl") }
{ include("box_plans.asl") }
available_requirements([arm]).
+!perform(move, lift, _Box, lifted(Me)) <- .my_name(Me); .wait(100).
