// no test plans: not a test file
+!help <- true.
