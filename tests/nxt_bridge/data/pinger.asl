// Pings the doctor while its robot action runs: the doctor must answer meanwhile.
!ping(1).

+!ping(N) : N <= 1000
  <- .send(doctor, achieve, ping(N));
     .wait(500);
     !ping(N + 1).
+!ping(N).
