// A doctor of the simulated rescue: attends an injured person found by the rescuer.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
available_requirements([r2]).
+!perform(rescue, a2, I, attended(Me)) <-
    ?outcome(rescue, a1, I, found(C));
    .my_name(Me);
    .wait(250);
    .print("attended ", I, " (", C, ")").
+!task_ended(T, S) <- .print("hook: ", T, " ", S).
