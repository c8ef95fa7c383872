// A member: its requirement comes from the project (role(R) in beliefs="..."); it performs
// fix or check on an item once it has the previous action's outcome.
{ include("teamwork.asl") }
{ include("chain_plans.asl") }
available_requirements([R]) :- role(R).

+!perform(job, fix, I, fixed(Me)) <-
    ?outcome(job, find, I, _); .my_name(Me); !work; .print("DID fix ", I, " by ", Me).
+!perform(job, check, I, checked(Me)) <-
    ?outcome(job, fix, I, _); .my_name(Me); !work; .print("DID check ", I, " by ", Me).
