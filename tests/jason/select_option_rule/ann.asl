// A select__option rule chooses among the applicable plans (Jason's selectOptionBB): here
// the plan whose label has the annotation `chosen`, taken apart with a variable label.
select__option(E, I, P, U) :-
   .print("event ", E, " intention ", I) &
   .print("plan ", P) &
   P = {@Label +!Trigger : Context <- Body} &
   Label =.. [Functor, Terms, Annots] &
   .member(chosen, Annots).

a(1). a(2). b(3).

+!g : a(X) <- .print("a ", X).
@picked[chosen] +!g : b(X) <- .print("b ", X).

!g.
!stop.
@s[chosen] +!stop <- .wait(300); .stopMAS.
