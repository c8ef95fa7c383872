// The minesweepers' task and plans, known to every robot of the team.
// detonate: detect each mine and blow it up in place (needs explosive charges).
plan(detonate, [detect, blast]).
action(blast, [explosive_charge]).
prerequisite(blast, detect).
// sweep: detect, disarm (after detect), remove (after disarm), mine by mine.
plan(sweep, [detect, disarm, remove]).
action(detect, [metal_detector]).
action(disarm, [voltage_sensor]).
action(remove, [robotic_arm]).
prerequisite(disarm, detect).
prerequisite(remove, disarm).
