// A variable at the top of a formula in a module takes the module's namespace when it is
// bound to a literal (goals, belief additions, tests); inside terms it does not.
{ include("m.asl", mm) }

!start.

+!start
   <- !mm::run(go);
      if (mm::fact(1)) { .print("mm::fact(1)") };
      if (fact(1)) { .print("fact(1)") };
      if (mm::plain) { .print("mm::plain") };
      if (plain) { .print("plain") };
      if (mm::a & mm::b) { .print("mm::a and mm::b") };
      if (a | b) { .print("a or b") };
      if (mm::result(R1)) { .print("mm::result ", R1) };
      if (result(R2)) { .print("result ", R2) };
      .stopMAS.

+!go <- .print("default go").
