{ include("counter.asl", a) }
{ include("counter.asl", b) }

count(100).

!start.

+!start
    <- !a::tick; !a::tick; !b::tick;
       !a::show; !b::show;
       ?count(C); .print("default count ", C);
       ?a::count(A); ?b::count(B); .print("a ", A, " b ", B);
       .findall(N, a::count(N), L1); .print("findall a: ", L1);
       .findall(NS, NS::count(_), L2); .print("namespaces with count: ", L2);
       .findall(p(NS2,V), NS2::count(V), L3); .print("all counts: ", L3);
       .count(_::count(_), K); .print("count of counts: ", K);
       a::count(5) =.. U; .print("univ ", U);
       Y = count(5); Y =.. U2; .print("univ default ", U2);
       !a::tell_me;
       +c::color(red);
       +c::~color(blue);
       ?c::color(Col); .print("c color ", Col);
       .findall(F, c::F, L4); .print("in c: ", L4);
       .print(a::count(1), " ", c::~color(blue), " ", ::b);
       .abolish(b::count(_));
       .findall(V5, b::count(V5), L5); .print("b after abolish: ", L5);
       .stopMAS.
