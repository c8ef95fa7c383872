// A module: its beliefs, rules and plans go into the namespace it is included in.
count(0).
double(X, Y) :- Y = X * 2.

+!tick <- ?count(N); -+count(N + 1); .print("tick in ", this_ns, ": ", N + 1).
+!show <- ?count(N); ?double(N, D); .print(this_ns, " count ", N, " doubled ", D).
+!tell_me <- .print("default value seen from ", this_ns, ": ", ::count(x), " ", default::count(7)).
