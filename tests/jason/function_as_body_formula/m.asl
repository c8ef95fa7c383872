// An arithmetic function written as a body formula loads, as in Jason. When it cannot be
// evaluated (math.median of a list with an atom, or of no numbers) Jason reports the error
// and runs it as an environment action, which fails the goal: the -!g plan handles it, and
// the goal-state events say failed.
!start.

+!start <- !g; !h; .wait(100); .print("end"); .stopMAS.

+!g <- .print("g starts"); math.median([1,1,3,a]); .print("g goes on").
-!g[error(E), code_line(L)] <- .print("g failed: ", E, " at line ", L).

+!h <- math.median([]); .print("h goes on").
-!h[error(E)] <- .print("h failed: ", E).
^!h[state(S)] : S == failed | S == finished <- .print("h is ", S).
