// IaResult constructors, IaCall helpers and the registry.
#include "agent/internal_action.h"

#include "agent/action_context.h"
#include "logic/unify.h"

namespace teamd {

IaResult IaResult::fail() {
  IaResult r(Kind::failed);
  r.failure_.error = intern("ia_failed");
  return r;
}

IaResult IaResult::fail(Failure failure) {
  IaResult r(Kind::failed);
  r.failure_ = std::move(failure);
  if (r.failure_.error == atoms::nil) r.failure_.error = intern("ia_failed");
  return r;
}

IaResult IaResult::error(std::string message, std::string_view type) {
  return fail(Failure{intern(type), std::move(message), {}});
}

IaResult IaResult::solutions(std::unique_ptr<SolutionSource> source) {
  IaResult r(Kind::solutions);
  r.source_ = std::move(source);
  return r;
}

bool IaCall::unify_arg(std::size_t i, const Term& value) const {
  const std::uint32_t span = var_span(value);
  const std::uint32_t value_offset = span ? env_.allocate(span) : 0;
  return unify(raw_arg(i), offset_, value, value_offset, env_);
}

QueryHost& IaCall::query_host() const { return agent_.query_host(); }

void IaRegistry::add(std::string_view name, InternalAction action) {
  actions_[intern(name)] = std::move(action);
}

const InternalAction* IaRegistry::find(AtomId name) const {
  auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : &it->second;
}

namespace {

class SingleSolution final : public SolutionSource {
 public:
  explicit SingleSolution(std::function<bool(Bindings&)> fn) : fn_(std::move(fn)) {}
  bool next(Bindings& env) override {
    if (done_) return false;
    done_ = true;
    return fn_(env);
  }

 private:
  std::function<bool(Bindings&)> fn_;
  bool done_ = false;
};

}  // namespace

std::unique_ptr<SolutionSource> single_solution(std::function<bool(Bindings&)> fn) {
  return std::make_unique<SingleSolution>(std::move(fn));
}

}  // namespace teamd
