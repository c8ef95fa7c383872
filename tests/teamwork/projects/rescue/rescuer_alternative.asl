available_requirements([r1]).
plans(rescue, [p_air, p]).
{ include("plan_air.asl") }
{ include("rescuer_base.asl") }
