// .stopMAS([Deadline[, ExitValue]]), .create_agent(Name, Source), .kill_agent(Name), .clone(Name):
// control of the multi-agent system from inside an agent.
#include "agent/action_context.h"
#include "stdlib/families.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// Jason's stopMAS: with a Deadline (ms), the agents get +jag_shutting_down(Deadline) and
// go on for that long; then the MAS stops with ExitValue.
IaResult stop_mas(IaCall& call) {
  int exit_code = 0;
  double deadline = 0;
  if (call.arity() >= 1 && call.arg(0).is_number())
    deadline = static_cast<int>(call.arg(0).number_value());
  if (call.arity() >= 2 && call.arg(1).is_number())
    exit_code = static_cast<int>(call.arg(1).number_value());
  call.agent().stop_mas_after(exit_code, deadline);
  return IaResult::success();
}

std::string text_of(const Term& t) {
  return t.is_string() ? std::string(t.string_value()) : to_string(t);
}

IaResult create_agent(IaCall& call) {
  if (call.arity() < 2)
    return IaResult::error(".create_agent needs a name and a source", "wrong_arguments");
  auto created = call.agent().create_agent(text_of(call.arg(0)), text_of(call.arg(1)));
  if (!created) return IaResult::error(created.error().message);
  if (call.arg_is_unbound_var(0)) call.unify_arg(0, Term::atom(*created));
  return IaResult::success();
}

// .clone(Name) (Jason's clone.java): a new agent with this one's beliefs and plans.
IaResult clone(IaCall& call) {
  if (call.arity() != 1)
    return IaResult::error("Wrong number of arguments for internal action 'clone'",
                           "wrong_arguments");
  auto cloned = call.agent().clone_agent(text_of(call.arg(0)));
  if (!cloned) return IaResult::error(cloned.error().message);
  return IaResult::success();
}

IaResult kill_agent(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".kill_agent needs a name", "wrong_arguments");
  return call.agent().kill_agent(text_of(call.arg(0))) ? IaResult::success() : IaResult::fail();
}

}  // namespace

void register_df(IaRegistry& registry);  // df_actions.cpp

void register_mas(IaRegistry& registry) {
  register_df(registry);
  registry.add(".stopMAS", stop_mas);
  registry.add(".create_agent", create_agent);
  registry.add(".kill_agent", kill_agent);
  registry.add(".clone", clone);
}

}  // namespace teamd
