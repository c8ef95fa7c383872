// The public internal-action API (<teamd/internal_actions.h>) over the interpreter's own:
// an ActionCall is an IaCall seen through the public interface, an ActionResult becomes
// an IaResult, and IaRegistry takes CppActions beside its own InternalActions.
#include <teamd/internal_actions.h>

#include "agent/action_context.h"
#include "agent/internal_action.h"

namespace teamd {
namespace {

class IaActionCall final : public ActionCall {
 public:
  explicit IaActionCall(IaCall& call) : call_(call) {}
  std::size_t arity() const override { return call_.arity(); }
  Term arg(std::size_t i) const override { return call_.arg(i); }
  bool unify_arg(std::size_t i, const Term& value) override { return call_.unify_arg(i, value); }
  const std::string& agent_name() const override { return call_.agent().name(); }
  void print(std::string_view line) override { call_.agent().print(line); }
  const Clock& clock() const override { return call_.agent().clock(); }

 private:
  IaCall& call_;
};

IaResult ia_result_of(const ActionResult& r) {
  switch (r.kind()) {
    case ActionResult::Kind::succeeded:
      return IaResult::success();
    case ActionResult::Kind::failed:
      return IaResult::fail();
    case ActionResult::Kind::error:
      break;
  }
  return IaResult::error(r.message(), r.error_type());
}

}  // namespace

ActionResult ActionResult::wrong_argument(std::string_view action, std::string_view reason) {
  std::string msg = "Wrong argument for internal action '";
  msg += action;
  msg += "': ";
  msg += reason;
  return error(std::move(msg), "wrong_arguments");
}

std::optional<ActionResult> ActionResult::check_arity(const ActionCall& call,
                                                      std::string_view action, std::size_t min,
                                                      std::size_t max) {
  if (call.arity() >= min && call.arity() <= max) return std::nullopt;
  std::string expected;
  if (min == max)
    expected = min == 1 ? " One argument is expected."
                        : " " + std::to_string(min) + " arguments are expected.";
  else
    expected =
        " From " + std::to_string(min) + " to " + std::to_string(max) + " arguments are expected.";
  std::string msg = "The internal action '";
  msg += action;
  msg += "' has not received the required number of argument(s).";
  msg += expected;
  return error(std::move(msg), "wrong_arguments");
}

void IaRegistry::add(std::string_view name, CppAction action) {
  add(name, InternalAction([action = std::move(action)](IaCall& call) {
        IaActionCall public_call(call);
        return ia_result_of(action(public_call));
      }));
}

}  // namespace teamd
