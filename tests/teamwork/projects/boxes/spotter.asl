// The initiator of the counts' tests: it spots the boxes (spot); with arm(yes) in its
// beliefs it has an arm too and counts as one of the two lifters.
{ include("teamwork.asl") }
{ include("box_plans.asl") }
mission(move, boxes).
available_requirements([eye, arm]) :- arm(yes).
available_requirements([eye]) :- not arm(yes).
boxes([1, 2, 3]).
heartbeat(300, 900).
real_time_floor(500).

+!perform(move, spot, box(K), at(K)) : boxes([K | Rest]) <- .wait(50); -+boxes(Rest).
+!perform(move, spot, none, _) : boxes([]).
+!perform(move, lift, _Box, lifted(Me)) <- .my_name(Me); .wait(100).
