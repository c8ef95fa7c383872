b(1)[x, y, z].
!g.
+!g <-
  T = t(1)[x, y]; T = t(1)[Z | R]; .print("1: ", Z, " ", R);
  t(2)[A | B] = t(2)[p, q]; .print("2: ", A, " ", B);
  ?b(1)[H | Tl]; .print("3: ", H, " ", Tl);
  if (t(3)[x | W] = t(3)[x, k]) { .print("4: ", W) } else { .print("4: no") };
  if (t(4)[k | W2] = t(4)[x, k]) { .print("5: ", W2) } else { .print("5: no") };
  if (t(5)[x, y] = t(5)[x | V]) { .print("6: ", V) } else { .print("6: no") };
  if (t(6)[a] = t(6)[b | V6]) { .print("7: ", V6) } else { .print("7: no") };
  if (t(7)[X7 | V7] = t(7)) { .print("8: ", X7, V7) } else { .print("8: no") };
  .stopMAS.
