// Sub-plans for belief events from outside (Jason(ER)'s e-plans): an external +tick runs
// the first applicable sub-plan of the running !g in a branch of g's intention; .done there
// achieves g.
!g(1).
+!g(N) <: false <- .print("start ", N); !inner(N); .wait(1000); .print("g waited").
{
   +tick(X) : X > 5 <- .print("tick in g ", X, " N=", N); .done.
   +tick(X) <- .print("small tick ", X, " N=", N).
   +!inner(M) <- .print("inner ", M). {
      +!deeper <- .print(deeper).
   }
}
+tick(X) <- .print("agent's own plan for tick ", X).
+!after <- .wait(700); .print("end"); .stopMAS.
!after.
