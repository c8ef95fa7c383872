// The counts' team plan: a spotter finds heavy boxes, and lifting one needs two members
// with an arm (count(lift, arm, 2)): two lifters in the team, checked by recognition,
// formation and repair.
plan(boxes, [spot, lift]).
action(spot, [eye]).
action(lift, [arm]).
count(lift, arm, 2).
prerequisite(lift, spot).
