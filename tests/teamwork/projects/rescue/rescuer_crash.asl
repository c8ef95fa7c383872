// The rescuer's robot disconnects after it found injured(2).
available_requirements([r1]).
team_policy(p, all).
{ include("rescuer_base.asl") }
+!outcome_received(rescue, a1, injured(2), _) <- .send(world, achieve, crash(rescuer, disconnected)).
