// Jason 3's goal conditions (<:) and sub-plans for the events of the plan's own intention.
!g(1).
+!g(N) <- .print("start ", N); .wait(500); .print("g waited"); +stop; .wait(400); .print("end g").
{
   // relevant only while !g runs, with g's N
   +tick(X) : X > 1 <- .print("tick in g ", X, " N=", N).
   +stop <- .print("stop seen in g, N=", N).
}
// the body ends first, then the intention waits until done_h holds
+!h <: done_h <- .print("h body"); .wait(100); .print("h body end").
// `false` never holds: .done ends the goal
+!h2 <: false <- .print("h2 body"); .wait(100); .done; .print("after done").
// the condition holds while the body still runs: the goal ends there
+!h3(Max) : Limit = Max * 2 <: count(C) & C >= Limit <- .print("h3 counting to ", Limit); !count.
+!count <- ?count(C); -+count(C + 1); .wait(250); !count.
count(0).
+!main <- !h; .print("after h"); !h2; .print("after h2"); !h3(1); ?count(C); .print("after h3, count ", C).
!main.
+!later <- .wait(300); +done_h.
!later.
!t.
+!t <- .wait(100); +tick(1); .wait(50); +tick(2); .wait(1100); .stopMAS.
