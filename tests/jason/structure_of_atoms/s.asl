// .structure of an atom depends on where it was written, as in Jason's parser: an atom
// operand of a relational operator (Z = atom) is a literal object, a structure; an atom
// argument (f(b), .structure(b)) is not. The value keeps what it is when passed on.
!t.

+!t <-
    !check(".structure(b)", .structure(b));
    Z = atom;
    !check("Z = atom", .structure(Z));
    .findall(T, .type(Z, T), Types); .print("types of Z: ", Types);
    X = f(b); X = f(Y);
    !check("Y from f(b)", .structure(Y));
    .findall(W, W = w, [V]);
    !check("V from W = w", .structure(V));
    +k(Z); ?k(K);
    !check("K from k(Z)", .structure(K));
    .term2string(S, "atom");
    !check("S from .term2string", .structure(S));
    if (Z == atom & Z = atom & atom = Z) { .print("Z equals atom") };
    .stopMAS.

+!check(What, Test) <- if (Test) { .print(What, ": structure") } else { .print(What, ": not a structure") }.
