!go.
+!go <- .wait(100); .send(b, achieve, hi(1)); .send(b, tell, v(2)); .send(b, tell, [w(1), w(2)]); .wait(200); .stopMAS.
