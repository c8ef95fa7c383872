// The goal-state events (^!g[state(S)[reason(R)]]) of goals put aside by .suspend and taken
// back by .resume: a goal waiting in a .wait, one that suspends itself, and one that is
// still an event (!!v in an atomic plan), logged in the order they come and shown at the end.
log([]).
kind(R, time(T)) :- R = wait(_)[time(T)].
kind(R, R) :- not (R = wait(_)[time(_)]).

!a.

+!a <- !!w(1); .wait(50); .suspend(w(1)); .wait(50);
       .suspended(w(1), R1); !show(w(1), R1);
       .resume(w(1)); .wait(400);
       !!s(2); .wait(50); .suspended(s(2), R2); !show(s(2), R2);
       .resume(s(2)); .wait(100);
       !e; .wait(100);
       ?log(L); .reverse(L, Events);
       for (.member(E, Events)) { .print(E) };
       .stopMAS.

+!show(G, R) : kind(R, K) <- .print(G, " is suspended: ", K).

+!w(X) <- .wait(300); .print("w(", X, ") done").
+!s(X) <- .suspend; .print("s(", X, ") goes on").
@[atomic] +!e <- !!v(3); .suspend(v(3));
    if (.desire(v(3))) { .print("v(3) is desired while suspended") };
    .resume(v(3)).
+!v(X) <- .print("v(", X, ") runs").

@[atomic] ^!w(X)[state(S)[reason(R)]] : log(L) & kind(R, K) <- -+log([w(X, S, K) | L]).
@[atomic] ^!s(X)[state(S)[reason(R)]] : log(L) & kind(R, K) <- -+log([s(X, S, K) | L]).
@[atomic] ^!v(X)[state(S)[reason(R)]] : log(L) & kind(R, K) <- -+log([v(X, S, K) | L]).
