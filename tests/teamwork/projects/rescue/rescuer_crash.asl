// The rescuer's robot disconnects after it found injured(2): its search stops there (a robot
// whose link is down finds nobody), so the mission cannot end before the loss is declared,
// however slow the machine (an emulator, a sanitizer) and however fast the others' actions.
available_requirements([r1]).
team_policy(p, all).
+!perform(rescue, a1, _, _) : found_count(2) <- .wait({+tw_never_happens}).
{ include("rescuer_base.asl") }
+!outcome_received(rescue, a1, injured(2), _) <- .send(world, achieve, crash(rescuer, disconnected)).
