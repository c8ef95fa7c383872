// A doctor of the simulated rescue: attends (a2) an injured person found by the rescuer.
// crash_on(Item, How) (in a variant file) makes the doctor's robot fail once at that item:
// the world agent then kills the doctor (How = killed) or tells it its robot link is
// down (How = disconnected).
{ include("teamwork.asl") }
{ include("plan_p.asl") }
available_requirements([r2]).
+!perform(rescue, a2, I, attended(Me)) : crash_on(I, How) <-
    -crash_on(I, How);  // the robot fails once at that item
    .my_name(Me);
    .print("crashing while attending ", I);
    .send(world, achieve, crash(Me, How));
    .wait(10000).
+!perform(rescue, a2, I, attended(Me)) <-
    ?outcome(rescue, a1, I, found(C));
    .my_name(Me);
    .wait(250);
    .print("attended ", I, " (", C, ")").
+!task_ended(T, S) <- .print("ended hook: ", T, " ", S).
{ include("plan_shaky.asl") }
+!perform(rescue, s2, I, _) <- .wait(50); .print("s2 on ", I, " failed"); .fail(error(equipment)).
