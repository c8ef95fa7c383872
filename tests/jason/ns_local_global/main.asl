{ include("lib.asl", m1) }
{ include("lib.asl", m2) }

!start.

+!start
    <- !m1::reveal; !m2::reveal;
       .findall(N, shared::note(N), L); .print("shared notes ", L);
       .findall(K, secret::key(K), S); .print("secret keys seen from main ", S);
       .count(_::key(_), C); .print("keys in any namespace ", C);
       .namespace(shared); .print("shared is a namespace");
       if (.namespace(secret)) { .print("secret is a namespace") } else { .print("secret is not a namespace here") };
       .findall(X, .namespace(X), All); .length(All, Len); .print("namespaces ", Len);
       .namespace_set_prop(shared, owner, lib);
       .namespace_set_prop(shared, size, 2);
       .namespace_set_prop(shared, color, blue);
       .namespace_get_prop(shared, owner, O); .print("owner ", O);
       .namespace_get_prop(shared, missing, M, none); .print("missing ", M);
       .findall(p(P,V), .namespace_get_prop(shared, P, V), Props); .print("props ", Props);
       .stopMAS.
