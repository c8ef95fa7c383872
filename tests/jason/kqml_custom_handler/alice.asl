age(31).
+!kqml_received(Sender, askOne, fullname, ReplyWith) <-
    .print("custom answer to ", Sender);
    .send(Sender, tell, "Alice Liddell", ReplyWith).
