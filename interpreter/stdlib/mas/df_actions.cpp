// Jason's directory facilitator: .df_register(Service[, Type]), .df_deregister(Service[, Type]),
// .df_search(Service[, Type], Agents), .df_subscribe(Service[, Type]). A service is a string
// or any term (its text); the type is accepted and ignored, as Jason's local infrastructure
// does. A subscriber is told provider(Agent, "Service")[source(df)] for every provider, now
// and later.
#include "agent/action_context.h"
#include "stdlib/families.h"
#include "stdlib/support/ia_support.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string service_of(const IaCall& call) {
  return stdlib::plain_text(stdlib::arg_value(call, 0));
}

IaResult df_register(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "df_register", 1, 2)) return std::move(*error);
  call.agent().df_register(service_of(call));
  return IaResult::success();
}

IaResult df_deregister(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "df_deregister", 1, 2)) return std::move(*error);
  call.agent().df_deregister(service_of(call));
  return IaResult::success();
}

IaResult df_search(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "df_search", 2, 3)) return std::move(*error);
  std::vector<Term> agents;
  for (const std::string& name : call.agent().df_search(service_of(call)))
    agents.push_back(Term::atom(intern(name)));
  return stdlib::truth(stdlib::unify_arg(call, call.arity() - 1, Term::list(agents)));
}

IaResult df_subscribe(IaCall& call) {
  if (auto error = stdlib::check_arity(call, "df_subscribe", 1, 2)) return std::move(*error);
  call.agent().df_subscribe(service_of(call));
  return IaResult::success();
}

}  // namespace

void register_df(IaRegistry& registry) {
  registry.add(".df_register", df_register);
  registry.add(".df_deregister", df_deregister);
  registry.add(".df_search", df_search);
  registry.add(".df_subscribe", df_subscribe);
}

}  // namespace teamd
