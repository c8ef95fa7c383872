// Jason's line of a plan (.intention's code_line): its label's, else that of what follows its trigger.
!g1.

+!g1
  : true
  <- !line(g1); !g2.

@l2
+!g2 <- !line(g2); !g3.

+!g3
   <: false
   <- !line(g3); !g4.
+!g4 <- !line(g4); !g5.
+!g5
  <- !line(g5); !g6.
+!g6 /* c */ : true & true <- !line(g6); .stopMAS.

+!line(G) <- .intention(_, _, [_, im(L, _, _, _) | _], current); _[code_line(N)] = L; .print(G, " ", N).
