// The synchronised joint action's team plan: a spotter finds heavy boxes, two members with an
// arm lift each box together (count(lift, arm, 2), synchronised(lift)), and the spotter
// carries it away once it is lifted (prerequisite(carry, lift)).
plan(heavy, [spot, lift, carry]).
action(spot, [eye]).
action(lift, [arm]).
action(carry, [eye]).
count(lift, arm, 2).
synchronised(lift).
prerequisite(lift, spot).
prerequisite(carry, lift).
