// Rules told to another agent: the receiver's `+R` puts each at the front of its key
// (as `+` does for beliefs), with fresh variables; `+>R` at the end.
big(N) :- N > 100.
big(N) :- N > 10 & N < 20.

!teach.
+!teach <- .relevant_rules(big(_), Rules);
      .print("Teaching ", Rules);
      .send(pupil, tell, Rules);
      .wait(200);
      .send(pupil, achieve, report).
