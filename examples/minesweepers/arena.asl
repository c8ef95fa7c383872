// The simulated minefield: mine positions and states, answering the robots' questions
// (askOne with a test goal, so each takes some mission time): detect, disarm, remove.
mine(m1, 12, 40). mine(m2, 55, 18). mine(m3, 80, 95). mine(m4, 130, 60). mine(m5, 170, 150).
state(m1, armed). state(m2, armed). state(m3, armed). state(m4, armed). state(m5, armed).

field(A, D, R) :- .count(state(_, armed), A) & .count(state(_, disarmed), D) & .count(state(_, removed), R).

+?detect(_Robot, M, X, Y) : mine(M, X, Y) & state(M, armed) & not detected(M) <-
    .wait(150);
    +detected(M).
+?detect(_Robot, none, -1, -1) <- .wait(150).

+?disarm(Robot, M, ok) : state(M, armed) & detected(M) <-
    .wait(300);
    -state(M, armed); +state(M, disarmed);
    .print(Robot, " disarmed ", M).
// A defuser lost while its cut was under way leaves the mine disarmed: the one that takes the
// item over finds it so (whether that loss is declared before or after the cut).
+?disarm(_Robot, M, already_disarmed(M)) : state(M, disarmed) <- .wait(50).
+?disarm(_Robot, M, not_armed(M)).

+?remove(_Robot, M, ok) : state(M, disarmed) <-
    .wait(200);
    -state(M, disarmed); +state(M, removed).
+?remove(Robot, M, exploded(M)) : state(M, armed) <-
    -state(M, armed); +state(M, exploded);
    .print("BOOM: ", Robot, " pulled out armed mine ", M).
+?remove(_Robot, M, no_mine(M)).
