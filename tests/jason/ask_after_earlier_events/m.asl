// Waking from sleep queues +jag_awaking ahead of the +!gg that a message brings; the askOne
// that follows is Jason's +!kqml_received event behind +!gg, so the plan +!gg adds answers it.
+jag_sleeping <- .print(sleeping).
+jag_awaking <- .print(awake).
+!gg <- .add_plan({+!kqml_received(Sender, askOne, fullname, ReplyWith) <- .send(Sender, tell, name("Maria"), ReplyWith)}, kk, begin).
