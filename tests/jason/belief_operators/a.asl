!go.
+!go <-
    +b(1); +<b(2); +>b(3); +b(1);
    .findall(X, b(X), L1); .print("after adds ", L1);
    -+c(1); -+c(2); .findall(Y, c(Y), L2); .print("c ", L2);
    ++d(1); .print("after ++");
    --d(1); .print("after --");
    -b(2); .findall(X2, b(X2), L3); .print("after -b(2) ", L3);
    .wait(100); .stopMAS.
+d(X) <- .print("event +d(", X, ")").
-d(X) <- .print("event -d(", X, ")").
+b(X) <- .print("event +b(", X, ")").
