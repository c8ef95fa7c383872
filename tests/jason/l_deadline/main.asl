!start.

+!start <- !slow[hard_deadline(100)]; .print("after slow"); !quick[hard_deadline(100)]; .print("after quick");
  .wait(200); !other[hard_deadline(50)]; .print("end").
+!slow <- .print("slow begins"); .wait(500); .print("slow not finished").
-!slow[error(E), error_msg(M)] <- .print("slow failed: ", E, " msg '", M, "'").
+!quick <- .print("quick").
-!quick <- .print("quick failed").
+!other <- .print("other begins"); .wait(300); .print("other not finished").
-!S <- .print("failure event ", S).
