exclusive(r1).   // one action at a time needing r1: the search and the discharges take turns
{ include("rescuer_lanes.asl") }
