!teach.
+!teach <-
    .send(student, tellHow, "+!greet(N) <- .print(\"hello \", N).");
    .send(student, tellHow, {@bye +!bye(N) <- .print("bye ", N)});
    .wait(200);
    .send(student, achieve, greet(teacher));
    .wait(200);
    .send(student, askHow, {+!greet(_)}, Plans);
    .print("student knows ", Plans);
    .send(student, untellHow, bye);
    .wait(200);
    .send(student, achieve, bye(teacher));
    .wait(300);
    .stopMAS.
