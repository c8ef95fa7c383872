// The goal-state events of .fail_goal: of a goal that is still an event (it becomes the
// -!g event) and of a subgoal waiting in a .wait (its intention goes on in the -!g plan).
log([]).
kind(R, time(T)) :- R = wait(_)[time(T)].
kind(R, R) :- not (R = wait(_)[time(_)]).

!a.

+!a <- !t1; .wait(100);
       !!top(2); .wait(50); .fail_goal(f(2)); .wait(100);
       ?log(L); .reverse(L, Events);
       for (.member(E, Events)) { .print(E) };
       .stopMAS.

@[atomic] +!t1 <- !!f(1); .fail_goal(f(1));
    if (not .desire(f(1))) { .print("f(1) is no longer desired") }.

+!top(X) <- !f(X); .print("top(", X, ") goes on").
+!f(X) <- .wait(300); .print("f(", X, ") done").
-!f(X) <- .print("f(", X, ") failed").

@[atomic] ^!f(X)[state(S)[reason(R)]] : log(L) & kind(R, K) <- -+log([f(X, S, K) | L]).
@[atomic] ^!top(X)[state(S)[reason(R)]] : log(L) & kind(R, K) <- -+log([top(X, S, K) | L]).
