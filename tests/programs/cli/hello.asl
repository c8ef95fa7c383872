// tests/command_line.cmake: one line, then the agent is idle and teamd ends with status 0.
!hello.
+!hello <- .print("hello from hello.asl").
