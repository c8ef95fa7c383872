// Drives a doctor robot (goto, attend, beep) and answers the pinger while the robot drives.
// The target comes from the .mas2j: beliefs="target(X, Y)".

!visit.

+!visit : target(X, Y)
  <- .print("goto start");
     goto(X, Y);
     .print("goto done");
     attend(1500);
     .print("attend done");
     beep;
     .print("beep done");
     !bad_action;
     !finish.

-!visit[error_msg(M)] : stop_on_failure
  <- .print("visit failed: ", M);
     .wait(2000);
     .print("stopping after the failure");
     .stopMAS.

-!visit[error_msg(M)]
  <- .print("visit failed: ", M);
     !finish.

+!bad_action <- fly(1).
-!bad_action[error_msg(M)] <- .print("fly failed: ", M).

+!finish : stop_on_failure <- .stopMAS.
+!finish <- .send(rescuer, tell, doctor_done).

+!ping(N)[source(S)] <- .print("pong ", N).

+nxt_connected(R) <- .print("connected ", R).
+nxt_disconnected(R, Why) <- .print("disconnected ", R, ": ", Why).
+pose(X, Y, H) : not pose_seen <- +pose_seen; .print("pose seen").
