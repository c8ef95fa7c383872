// Jason 3's .set, .queue and .map: collections bound to variables, changed in place.
!sets.

+!sets
   <- .set.create(S);
      .print("empty set ", S);
      .set.add(S, a);
      .set.add_all(S, [5, b, p(2), a, "s", 1.5]);
      .print("set ", S);
      .set.remove(S, b);
      .set.union(S, [a, 1]);
      .length(S, N);
      .print("after union ", S, " size ", N);
      .type(S, T);
      .print("type ", T);
      .set.difference(S, [1, a]);
      .findall(K, .member(K, S), L);
      .print("members ", L);
      .set.add(S, 5);
      .set.intersection(S, [5, z]);
      .set.copy(S, Bak);
      .set.clear(S);
      .print("cleared ", S, " copy ", Bak);
      .set.add(New, x);             // a free variable becomes a new set
      .set.add(New, x);
      .set.to_list(New, NL);
      .print("new ", New, " as list ", NL);
      if (.member(x, New)) { .print("x in set") };
      if (not .member(y, New)) { .print("y not in set") };
      X = New;
      .set.add(X, w);               // the same set, seen through another variable
      .print("shared ", New);
      .set.create(S2);
      .set.add_all(S2, [w, x]);
      if (S2 == New) { .print("equal sets") } else { .print("different sets") };
      if (S2 = New) { .print("sets unify") } else { .print("sets do not unify") };
      !queues.

+!queues
   <- .queue.create(Q);
      .print("empty queue ", Q);
      .queue.add(Q, a);
      .queue.add(Q, b);
      .queue.add_all(Q, [c, d, e]);
      .print("queue ", Q);
      .queue.head(Q, H);
      .queue.remove(Q, H2);
      .length(Q, N);
      .print("head ", H, " removed ", H2, " now ", Q, " size ", N);
      .type(Q, T);
      .print("type ", T);
      for (.member(V, Q)) { .print("item ", V) };
      .queue.to_list(Q, L);
      .print("list ", L);
      .queue.copy(Q, C);
      .queue.clear(Q);
      .print("cleared ", Q, " copy ", C);
      if (.queue.head(Q, _)) { .print("head of empty") } else { .print("no head of empty") };
      .queue.create(P, priority);
      .queue.add(P, d);
      .queue.add(P, c);
      .queue.add_all(P, [b, d, a, s(3, x), s(1, y), 7]);
      .print("priority ", P);
      while (.queue.remove(P, I)) { .print("next ", I) };
      !maps.

+!maps
   <- .map.create(M);
      .print("empty map ", M);
      .map.put(M, a, 10);
      .map.put(M, b, ok);
      .map.put(M, a, 20);
      .map.put(M, p(1), [x, y]);
      .print("map ", M);
      .length(M, N);
      .type(M, T);
      .print("size ", N, " type ", T);
      if (.map.key(M, a)) { .print("key a") };
      if (.map.value(M, ok)) { .print("value ok") };
      .findall(K, .map.key(M, K), Ks);
      .findall(V, .map.value(M, V), Vs);
      .print("keys ", Ks, " values ", Vs);
      .findall([K2, V2], .map.key(M, K2) & .map.get(M, K2, V2), KVs);
      .print("pairs ", KVs);
      .map.get(M, a, A);
      .map.get(M, c, D, 0);
      .print("a ", A, " c ", D);
      if (.map.get(M, c, _)) { .print("c found") } else { .print("c not found") };
      .map.remove(M, a, R);
      .print("removed ", R, " now ", M);
      .map.copy(M, Bak);
      .map.clear(M);
      .print("cleared ", M, " copy ", Bak);
      for (.map.key(Bak, K3) & .map.get(Bak, K3, V3)) { .print(K3, " -> ", V3) };
      !in_rules.

// a rule changes a set in place: the change stays (no undo on backtracking)
grow(S, []).
grow(S, [H|T]) :- .set.add(S, H) & grow(S, T).
+!in_rules
   <- ?grow(S, [c, a, b, a]);
      .print("grown ", S);
      L = [S, 1];
      .print("in a list ", L, " ", f(S));
      .stopMAS.
