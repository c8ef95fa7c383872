!g.
+!g <- .print("tab\tend"); .print("nl\nend"); .print("q\"end"); .print("bs\\end"); .print("bsn\\nend");
  .print("oct\101end"); .print(f("t\tq\"b\\n")); .length("a\tb", L); .print(L);
  .term2string(T, "g(\"x\\ty\")"); .print(T); .concat("a\\", "b", C); .print(C); .print("sq\'end");
  .stopMAS.
