// .copy_term(T, Copy) (Jason's copy_term.java): Copy = T with every free variable replaced
// by a fresh unnamed one (the same variable twice stays one variable). T must be a literal
// or a list (Jason casts it to Literal: anything else is a Java error, error(unknown)).
// .rename_apart(T, Copy) (Jason's rename_apart.java): the same on T as written in the plan
// (only a variable T itself is looked up), so variables inside T are renamed even when
// they are bound: .rename_apart(f(X), C) gives C = f(_N) whatever X is.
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

// The term as written, its variables renumbered 0..n-1 and unnamed, bindings ignored.
Term rename_as_written(const Term& t, std::vector<std::uint32_t>& seen) {
  switch (t.kind()) {
    case TermKind::var: {
      for (std::size_t i = 0; i < seen.size(); ++i)
        if (seen[i] == t.var_index())
          return Term::var(static_cast<std::uint32_t>(i), atoms::anonymous);
      seen.push_back(t.var_index());
      return Term::var(static_cast<std::uint32_t>(seen.size() - 1), atoms::anonymous);
    }
    case TermKind::structure: {
      std::vector<Term> args;
      for (const Term& a : t.args()) args.push_back(rename_as_written(a, seen));
      Term annots = rename_as_written(t.annots(), seen);
      return Term::structure(t.functor(), std::move(args), std::move(annots), t.negated());
    }
    case TermKind::cons: {
      Term tail;
      std::vector<Term> items = list_items(t, &tail);
      for (Term& item : items) item = rename_as_written(item, seen);
      return Term::list(items, rename_as_written(tail, seen));
    }
    case TermKind::expr: {
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(rename_as_written(o, seen));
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
    if (!original.is_literal() && !original.is_list() && !original.is_var())
      return java_exception();
    return truth(unify_arg_standalone(call, 1, unnamed_vars(original)));
  });
  registry.add(".rename_apart", [](IaCall& call) {
    if (auto error = check_arity(call, "rename_apart", 2, 2)) return std::move(*error);
    const auto d = call.deref(0);
    Term written = *d.term;
    if (!call.raw_arg(0).is_var()) written = call.raw_arg(0);
    if (written.is_var())
      return truth(unify_arg_standalone(call, 1, Term::var(0, atoms::anonymous)));
    if (!written.is_literal() && !written.is_list()) return java_exception();
    std::vector<std::uint32_t> seen;
    return truth(unify_arg_standalone(call, 1, rename_as_written(written, seen)));
  });
}

}  // namespace teamd::stdlib
