!s.
+!s <- .at("now +300", {+!g(1)}); .at("now +1 s", {+!g(2)}); .at("now + 100 ms", {+b});
  .print(scheduled).
+!g(X) <- .print(g(X)); if (X == 2) { .at("later", {+!h}) }.
+b <- .print(b).
-!g(X)[error(E), error_msg(M)] <- .print(E, " ", M); .stopMAS.
