// Jason's performatives page: tell, untell, achieve, signal, askOne, askAll, tellHow, askHow.
!go.
+!go <- .send(b, tell, v(10)); .wait(100);
        .send(b, askOne, v(X), A); .print("askOne ", A);
        .send(b, untell, v(10)); .wait(100);
        .send(b, askOne, v(_), A2); .print("after untell ", A2);
        .send(b, achieve, g(10)); .wait(100);
        .send(b, signal, hi); .send(b, signal, hi); .wait(100);
        .send(b, askAll, w(_), L); .print("askAll ", L);
        .send(b, tellHow, "+!start[source(X)] <- .print(hello, X)."); .wait(100);
        .send(b, achieve, start); .wait(100);
        .send(b, askHow, {+!g(_)}, P); .print("askHow ", P);
        .stopMAS.
