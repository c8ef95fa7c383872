// The world of the simulated rescue: makes robots fail when a doctor asks it to.
+!crash(D, killed) <- .print("killing ", D); .kill_agent(D).
// body_down and body_up are states, as an environment's percepts are: telling one untells the other.
+!crash(D, disconnected) <-
    .print("robot of ", D, " disconnected");
    .send(D, untell, body_up(D));
    .send(D, tell, body_down(D, link_lost)).
+!crash(D, lost) <- .print("telling rescuer that ", D, " is lost"); .send(rescuer, tell, member_lost(D)).
+!crash(D, blink) <-
    .print("robot of ", D, " disconnected");
    .send(D, untell, body_up(D));
    .send(D, tell, body_down(D, link_lost));
    .wait(300);
    .print("robot of ", D, " connected again");
    .send(D, untell, body_down(D, link_lost));
    .send(D, tell, body_up(D)).
