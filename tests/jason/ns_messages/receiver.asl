+weather::temp(T)[source(S)] <- .print("weather temp ", T, " from ", S).
+temp(T)[source(S)] <- .print("default temp ", T, " from ", S).
-weather::temp(T) <- .print("weather temp ", T, " untold").
+N::temp(T) : N \== default <- .print("some namespace ", N, " temp ", T).
+!jobs::start(X)[source(S)] <- .print("job ", X, " started for ", S).
+!report <- .findall(t(N,T), N::temp(T), L); .print("temps ", L);
            .findall(N, .namespace(N), NSs); .print("namespaces ", NSs).
