available_requirements([r1]).
plans(rescue, [p_shaky, p]).
max_attempts(2).
{ include("plan_shaky.asl") }
{ include("rescuer_base.asl") }
+!perform(rescue, s1, site(1), scanned) : not scanned <- +scanned; .print("s1 scanned site(1)").
+!perform(rescue, s1, none, _).
