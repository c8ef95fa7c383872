// An airlift plan: b1 needs a helicopter (r9), which nobody has.
plan(p_air, [b1]).
action(b1, [r9]).
