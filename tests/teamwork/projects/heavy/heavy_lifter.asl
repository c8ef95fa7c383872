// A lifter of the synchronised tests: one arm; a lift takes lift_ms(Ms) (told by the test,
// default 200 mission ms); fail_first(Box) makes its first lift of Box fail halfway. It tells
// the initiator when each lift starts and the span of each lift that ends.
{ include("teamwork.asl") }
{ include("heavy_plans.asl") }
available_requirements([arm]).
lift_time(D) :- lift_ms(D).
lift_time(200) :- not lift_ms(_).

+!perform(T, lift, Box, lifted(Me)) <-
    .my_name(Me); ?initiator(T, L);
    .nano_time(S);
    .send(L, tell, lift_start(Box, Me, S));
    !maybe_fail(Box);
    ?lift_time(D); .wait(D);
    .nano_time(E);
    .send(L, tell, lift_span(Box, Me, S, E)).
+!maybe_fail(Box) : fail_first(Box) & not failed_once(Box) <-
    +failed_once(Box); .wait(50); .fail(error(dropped)).
+!maybe_fail(_).
