size(1).
+!show(N) <- .my_name(Me); .findall(C, color(C), L); .findall(S, size(S), SL); .print(Me, " ", N, " ", L, " ", SL).
