// .stopMAS([Deadline[, ExitValue]]), .create_agent(Name, Source), .kill_agent(Name):
// control of the multi-agent system from inside an agent.
#include "agent/agent.h"
#include "stdlib/families.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

IaResult stop_mas(IaCall& call) {
  int exit_code = 0;
  if (call.arity() >= 2 && call.arg(1).is_number()) exit_code = static_cast<int>(call.arg(1).number_value());
  call.agent().host().stop_mas(exit_code);
  return IaResult::success();
}

std::string text_of(const Term& t) {
  return t.is_string() ? std::string(t.string_value()) : to_string(t);
}

IaResult create_agent(IaCall& call) {
  if (call.arity() < 2) return IaResult::error(".create_agent needs a name and a source", "wrong_arguments");
  auto created = call.agent().host().create_agent(text_of(call.arg(0)), text_of(call.arg(1)), call.agent());
  if (!created) return IaResult::error(created.error().message);
  if (call.arg_is_unbound_var(0)) call.unify_arg(0, Term::atom(*created));
  return IaResult::success();
}

IaResult kill_agent(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".kill_agent needs a name", "wrong_arguments");
  return call.agent().host().kill_agent(text_of(call.arg(0))) ? IaResult::success() : IaResult::fail();
}

}  // namespace

void register_mas(IaRegistry& registry) {
  registry.add(".stopMAS", stop_mas);
  registry.add(".create_agent", create_agent);
  registry.add(".kill_agent", kill_agent);
}

}  // namespace teamd
