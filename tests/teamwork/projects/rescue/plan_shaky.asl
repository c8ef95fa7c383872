// A plan whose second action always fails at the doctors (see doctor_base.asl).
plan(p_shaky, [s1, s2]).
action(s1, [r1]).
action(s2, [r2]).
prerequisite(s2, s1).
