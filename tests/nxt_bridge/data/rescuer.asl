// Drives a rescuer robot: runs the search tour, reports what it finds, removes each
// sheet (the operator), stops the MAS when the search has ended and the doctor is done.
!search.

+!search
  <- .print("search start");
     start_search;
     .print("search action done").

-!search[error_msg(M)] <- .print("search failed: ", M).

+found(K, X, Y, C)
  <- .print("found ", K, " ", C, " at ", X, " ", Y);
     remove_sheet(K);
     .print("removed ", K).

-found(K, X, Y, C) <- true.

+search_ended <- .print("search ended"); !maybe_stop.
+doctor_done[source(doctor)] <- .print("doctor done"); !maybe_stop.

+!maybe_stop : search_ended & doctor_done[source(doctor)] <- .print("all done"); .stopMAS.
+!maybe_stop.

+nxt_connected(R) <- .print("connected ", R).
+nxt_disconnected(R, Why) <- .print("disconnected ", R, ": ", Why).
