// What every robot of the rescue knows: the thesis's plan p (chapter 3) and the severity scale.
// a1 search (r1, the rescuer), a2 attend (r2, a doctor; needs a1's location),
// a3 discharge (r1, the rescuer; after a2).
plan(p, [a1, a2, a3]).
action(a1, [r1]).
action(a2, [r2]).
action(a3, [r1]).
prerequisite(a2, a1).
prerequisite(a3, a2).

// Severity from the colour of the sheet, as in the thesis: Red 3, Navy 2, Green 1.
severity(red, 3).
severity(navy, 2).
severity(green, 1).
severity(C, 1) :- not .member(C, [red, navy, green]).

// Mission clock: seconds (one decimal) of mission time since t0 (scaled by --speed).
mission_seconds(S) :- t0(T0) & .nano_time(N) & S = math.round((N - T0) / 100000000) / 10.

// A robot link that drops comes back by itself (the bridge reconnects and resends the
// robot's commands): a member leaves the team only when its link stays down this long.
link_grace(8000).
