v(3). v(1). v(2).
w(1,a)[source(x)].
+!kqml_received(Sender, askOne, fullname, MsgId) <- .send(Sender, tell, fullname("Rob Ert"), MsgId).
+t(X)[source(S)] <- .print("t ", X, " src ", S).
+!g[source(S)] <- .print("g src ", S).
