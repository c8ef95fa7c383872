+!run(G)
   <- !G;                 // the module's go
      B = fact(1);
      +B;                 // mm::fact(1)
      ?B;
      .print("tested ", B);
      ?mm::fact(N);
      .print("in mm: fact(", N, ")");
      +result([G, B]);    // arguments keep no namespace
      X = plain;
      -+X;
      L = [a, b];
      for (.member(E, L)) { +E };
      .print("done").

+!go <- .print("module go").
