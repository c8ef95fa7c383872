// A module with a namespace of its own (local) and a shared one (global).
{ begin namespace(secret, local) }
key(42).
{ end }
{ begin namespace(shared, global) }
note(from_lib).
{ end }
+!reveal <- ?secret::key(K); .print("the key in ", this_ns, " is ", K).
