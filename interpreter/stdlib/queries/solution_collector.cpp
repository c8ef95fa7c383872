// Fresh variables are numbered limit_ + k while the query runs; once the query is undone
// the bindings are back to limit_ slots, so allocating `fresh_` slots gives exactly
// those numbers.
#include "stdlib/queries/solution_collector.h"

#include "agent/action_context.h"
#include "logic/arith.h"

namespace teamd::stdlib {

SolutionCollector::SolutionCollector(const IaCall& call)
    : call_(call),
      env_(call.env()),
      offset_(call.offset()),
      mark_(call.env().mark()),
      limit_(call.env().size()) {}

std::optional<Error> SolutionCollector::for_each(
    const Term& formula, const std::function<void(SolutionCollector&)>& on_solution) {
  std::optional<Error> error;
  {
    Query query(call_.query_host(), env_, formula, offset_, call_.agent().settings().query_limits);
    while (query.next()) {
      renamed_.clear();
      on_solution(*this);
    }
    error = query.error();
  }
  env_.undo(mark_);
  if (fresh_ > 0) env_.allocate(fresh_);
  return error;
}

Term SolutionCollector::copy(const Term& t_in, std::uint32_t offset_in) {
  const auto d = env_.deref(t_in, offset_in);
  const Term t = *d.term;
  const std::uint32_t offset = d.offset;
  switch (t.kind()) {
    case TermKind::var: {
      const std::uint32_t slot = offset + t.var_index();
      if (slot < limit_) return Term::var(slot, t.var_name());
      auto [it, added] = renamed_.try_emplace(slot, limit_ + fresh_);
      if (added) ++fresh_;
      return Term::var(it->second, atoms::anonymous);
    }
    case TermKind::atom:
    case TermKind::number:
    case TermKind::string:
    case TermKind::object:
      return t;
    case TermKind::structure: {
      if (t.is_plain()) return t;
      std::vector<Term> args;
      args.reserve(t.arity());
      for (const Term& a : t.args()) args.push_back(copy(a, offset));
      Term annots = t.has_annots() ? copy(t.annots(), offset) : Term();
      return Term::structure(t.functor(), std::move(args), std::move(annots), t.negated());
    }
    case TermKind::cons: {
      if (t.is_plain()) return t;
      std::vector<Term> heads;
      Term cursor = t;
      std::uint32_t off = offset;
      for (;;) {
        heads.push_back(copy(cursor.head(), off));
        const auto next = env_.deref(cursor.tail(), off);
        if (!next.term->is_cons()) {
          const Term tail = copy(*next.term, next.offset);
          return Term::list(heads, tail);
        }
        cursor = *next.term;
        off = next.offset;
      }
    }
    case TermKind::expr: {
      if (is_arithmetic_expr(t))
        if (auto value = evaluate(t, offset, env_); value.ok()) return Term::number(*value);
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(copy(o, offset));
      return Term::expr(t.op(), std::move(operands), t.function());
    }
  }
  return t;
}

}  // namespace teamd::stdlib
