// A list of goals asked of another agent: Jason's kqml plans start them one at a time
// (`!!` each, from an intention of their own), while the receiver's other intention goes on.
!go.
+!go <- .wait(100); .send(worker, achieve, count); .send(worker, achieve, [job(1), job(2), job(3)]);
      .wait(300); .stopMAS.
