// Arithmetic functions defined by rules ({ register_function("name", Arity, "rule") }), as
// Jason's RuleToFunction evaluates them: the query rule(A1, ..., An, R), R of its first
// solution, which must be a number.
#include "agent/agent.h"
#include "logic/unify.h"
#include "terms/term_print.h"

namespace teamd {

Expected<double> Agent::user_function(AtomId name, const std::vector<Term>& args) {
  const AgentProgram::Function* function = nullptr;
  for (const AgentProgram::Function& f : functions_)
    if (f.name == name && f.arity == args.size()) function = &f;
  if (!function) return Error{"unknown arithmetic function " + std::string(atom_name(name))};
  // The arguments are standalone terms (their variables 0..k-1 each): rename them apart.
  std::vector<Term> query_args;
  Bindings env;
  for (const Term& arg : args) {
    const std::uint32_t span = var_span(arg);
    const std::uint32_t offset = span ? env.allocate(span) : 0;
    query_args.push_back(span ? instantiate(arg, offset, env) : arg);
  }
  const std::uint32_t result = env.allocate(1);
  query_args.push_back(Term::var(result, intern("__RuleToFunctionResult")));
  const Term query = Term::structure(function->rule, query_args);
  Query q(*this, env, query, 0, settings_.query_limits);
  if (!q.next()) {
    if (q.error()) return *q.error();
    return Error{"No solution was found for rule " + to_string(resolve(query, 0, env))};
  }
  const auto value = env.deref(query.arg(query.arity() - 1), 0);
  if (value.term->is_number()) return value.term->number_value();
  return Error{"The result of " + to_string(resolve(query, 0, env)) +
               " (=" + to_string(resolve(*value.term, value.offset, env)) + ") is not numeric!"};
}

}  // namespace teamd
