// comments of both kinds
/* a block
   comment */
!a. !b. !c(1).
+!a.
+!b : true <- true.
+!c(X) : X > 0 <- .print("c ", X); !a; !b.
+!c(_) <- .print("never").
-!d.
