b.
c.

!start.

+!start <- R = {a :- b & c}; .print(R); +R;
  if (a) { .print("a holds") } else { .print("no a") };
  X = {x(V) :- V > 10}; .print(X); +X;
  if (x(11)) { .print("x(11)") };
  if (not x(5)) { .print("not x(5)") };
  .send(self, tell, {y(W) :- W = 3}); .wait(50);
  if (y(Z)) { .print("told rule gives ", Z) } else { .print("told rule not added") }.
