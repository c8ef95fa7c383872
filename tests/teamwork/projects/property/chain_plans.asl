// The property tests' team plan: three roles, each action needing the previous one's
// outcome; two members able to do the middle one.
plan(chain, [find, fix, check]).
action(find, [eye]).
action(fix, [hand]).
action(check, [gauge]).
prerequisite(fix, find).
prerequisite(check, fix).
teamwork_quiet.
// Every perform takes a little while (mission ms), in a random order.
+!work : slow <- .wait(1000).
+!work <- .random(R); .wait(20 + R * 60).
