// idle until the driver's ping: one message handled, one sent.
+ping[source(D)] <- .send(D, achieve, pong).
