// A rescuer whose search is slow (a find every 2 s, against 300 ms to attend and discharge) and whose discharges are quick: with
// lanes it discharges while the search goes on; with exclusive(r1) (lanes_exclusive.mas2j
// adds it through rescuer_lanes_exclusive.asl) its a1 and a3 never overlap.
{ include("teamwork.asl") }
{ include("plan_p.asl") }
mission(rescue, p).
available_requirements([r1]).
formation_deadline(300).
victims([1, 2, 3]).

!start.
+!start <- !check_requirements(rescue); .print("mission accomplished"); .stopMAS.
-!start[error(E)] <- .print("mission failed: ", E); .stopMAS(0, 4).

+!perform(rescue, a1, I, found(red)) : victims([K | Rest]) <-
    .print("a1 begins");
    .wait(2000);
    -+victims(Rest);
    I = injured(K);
    .print("found ", I);
    .print("a1 ends").
+!perform(rescue, a1, none, _) : victims([]) <- .print("search over").
+!perform(rescue, a3, I, discharged) <-
    .print("a3 begins");
    .wait(50);
    .print("discharged ", I);
    .print("a3 ends").
