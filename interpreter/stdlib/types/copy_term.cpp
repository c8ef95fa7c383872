// .copy_term(T, Copy) (Jason's copy_term.java): Copy = T with every free variable replaced
// by a fresh unnamed one (the same variable twice stays one variable). T must be a literal
// or a list (Jason casts it to Literal: anything else is a Java error, error(unknown)).
#include "stdlib/support/ia_support.h"
#include "stdlib/types/types.h"

namespace teamd::stdlib {
namespace {

// The standalone term with its variables unnamed (printed _N).
Term unnamed_vars(const Term& t) {
  if (t.is_ground()) return t;
  switch (t.kind()) {
    case TermKind::var:
      return Term::var(t.var_index(), atoms::anonymous);
    case TermKind::structure: {
      std::vector<Term> args;
      for (const Term& a : t.args()) args.push_back(unnamed_vars(a));
      return Term::structure(t.functor(), std::move(args), unnamed_vars(t.annots()), t.negated());
    }
    case TermKind::cons: {
      Term tail;
      std::vector<Term> items = list_items(t, &tail);
      for (Term& item : items) item = unnamed_vars(item);
      return Term::list(items, unnamed_vars(tail));
    }
    case TermKind::expr: {
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(unnamed_vars(o));
      return Term::expr(t.op(), std::move(operands), t.function());
    }
    default:
      return t;
  }
}

}  // namespace

void register_copy_term(IaRegistry& registry) {
  registry.add(".copy_term", [](IaCall& call) {
    if (call.arity() < 2) return java_exception();
    const Term original = resolve(call.raw_arg(0), call.offset(), call.env());
    if (!original.is_literal() && !original.is_list() && !original.is_var()) return java_exception();
    return truth(unify_arg_standalone(call, 1, unnamed_vars(original)));
  });
}

}  // namespace teamd::stdlib
