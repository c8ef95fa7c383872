// A defuser robot: a voltage sensor finds the wire to cut.
{ include("teamwork.asl") }
{ include("minefield_plans.asl") }
available_requirements([voltage_sensor]).
+!perform(clear_field, disarm, Mine, disarmed(Me)) <-
    .my_name(Me);
    ?outcome(clear_field, detect, Mine, at(X, Y));
    .print("disarming ", Mine, " at (", X, ",", Y, ")");
    .send(arena, askOne, disarm(Me, Mine, R), disarm(_, _, R));
    if (R == already_disarmed(Mine)) { .print(Mine, " was disarmed already") }
    elif (R \== ok) { .fail(error(R)) }.
