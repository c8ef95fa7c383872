// The thesis's rescue plan p: a1 search (r1), a2 attend (r2, after a1), a3 discharge (r1, after a2).
plan(p, [a1, a2, a3]).
action(a1, [r1]).
action(a2, [r2]).
action(a3, [r1]).
prerequisite(a2, a1).
prerequisite(a3, a2).
