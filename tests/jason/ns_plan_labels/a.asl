// A plan label written in a module is in the module's namespace (Jason's
// Pred(namespace, label)), as the plan's trigger is.
{ include("m.asl", mm) }

@top +!g <- .print("default g").

!start.

+!start
   <- .relevant_plans({+!mm::g}, _, L1);
      .print("labels in mm: ", L1);
      .relevant_plans({+!g}, _, L2);
      .print("labels in default: ", L2);
      if (.plan_label(P, mm::lm)) { .print("found mm::lm") } else { .print("no mm::lm") };
      if (.plan_label(_, lm)) { .print("found lm") } else { .print("no lm") };
      .remove_plan(mm::lm);
      .relevant_plans({+!mm::g}, _, L3);
      .print("after removing mm::lm: ", L3);
      !mm::g;
      .stopMAS.
