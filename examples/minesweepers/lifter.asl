// A lifter robot: its arm pulls disarmed mines out of the ground.
{ include("teamwork.asl") }
{ include("minefield_plans.asl") }
available_requirements([robotic_arm]).
+!perform(clear_field, remove, Mine, removed) <-
    .my_name(Me);
    .send(arena, askOne, remove(Me, Mine, R), remove(_, _, R));
    if (R == ok) { .print("removed ", Mine) } else { .fail(error(R)) }.
