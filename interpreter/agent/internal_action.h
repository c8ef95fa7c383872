// The interface of internal actions (`.print`, `.member`, `lib.act` ...): one function per
// action, registered by name. An action sees its arguments in the caller's bindings and
// succeeds, fails with Jason's error annotations, yields solutions, or suspends.
#pragma once

#include <teamd/internal_actions.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "logic/bindings.h"
#include "logic/solver.h"
#include "program/source_pos.h"

namespace teamd {

class ActionContext;
class Agent;
struct Intention;

// Why a step failed: Jason's error(Type) and error_msg annotations plus any extra ones.
struct Failure {
  AtomId error = atoms::nil;  // e.g. ia_failed, internal_action, wrong_arguments
  std::string message;        // error_msg
  std::vector<Term> annots;   // further annotations for the -!g event
};

class IaResult {
 public:
  enum class Kind { succeeded, failed, solutions, suspended };

  static IaResult success() { return IaResult(Kind::succeeded); }
  // Plain failure: Jason's error(ia_failed).
  static IaResult fail();
  static IaResult fail(Failure failure);
  static IaResult error(std::string message, std::string_view type = "internal_action");
  // Backtracking actions: in a body the first solution is taken; in a formula, all.
  static IaResult solutions(std::unique_ptr<SolutionSource> source);
  // The intention waits; the action has arranged how it is resumed (Agent::resume_*).
  static IaResult suspend() { return IaResult(Kind::suspended); }

  Kind kind() const { return kind_; }
  const Failure& failure() const { return failure_; }
  std::unique_ptr<SolutionSource>& source() { return source_; }

 private:
  explicit IaResult(Kind kind) : kind_(kind) {}
  Kind kind_;
  Failure failure_;
  std::unique_ptr<SolutionSource> source_;
};

// One call of an internal action. Thread: the calling agent's only.
class IaCall {
 public:
  IaCall(ActionContext& agent, Intention* intention, Bindings& env, std::uint32_t offset,
         const Term& literal, SourcePos pos)
      : agent_(agent),
        intention_(intention),
        env_(env),
        offset_(offset),
        literal_(literal),
        pos_(pos) {}

  // What the action may touch of the calling agent (agent/action_context.h).
  ActionContext& agent() const { return agent_; }
  // The calling intention; null when the action is used in a context or rule.
  Intention* intention() const { return intention_; }
  Bindings& env() const { return env_; }
  std::uint32_t offset() const { return offset_; }
  const Term& literal() const { return literal_; }
  const SourcePos& pos() const { return pos_; }

  std::size_t arity() const { return literal_.arity(); }
  const Term& raw_arg(std::size_t i) const { return literal_.args()[i]; }
  // The argument resolved to a standalone term (arithmetic evaluated).
  Term arg(std::size_t i) const { return resolve(raw_arg(i), offset_, env_); }
  // The argument with bindings followed (valid until the bindings grow).
  Bindings::Deref deref(std::size_t i) const { return env_.deref(raw_arg(i), offset_); }
  bool arg_is_unbound_var(std::size_t i) const { return deref(i).term->is_var(); }
  // Unifies argument i with a standalone term (its variables get fresh slots).
  bool unify_arg(std::size_t i, const Term& value) const;
  // The query host of the agent, for actions that evaluate formulas (.findall, .count).
  QueryHost& query_host() const;

 private:
  ActionContext& agent_;
  Intention* intention_;
  Bindings& env_;
  std::uint32_t offset_;
  const Term& literal_;
  SourcePos pos_;
};

using InternalAction = std::function<IaResult(IaCall&)>;

// Internal actions by name. Filled once before agents run; read-only afterwards, so it
// may be shared by all agents of a MAS.
class IaRegistry final : public ActionRegistry {
 public:
  void add(std::string_view name, InternalAction action);
  // An action on the public API (<teamd/internal_actions.h>; agent/cpp_actions.cpp).
  void add(std::string_view name, CppAction action) override;
  const InternalAction* find(AtomId name) const;

 private:
  std::unordered_map<AtomId, InternalAction> actions_;
};

// Runs the internal action named by `literal` for `agent` (agent.cpp): its result, or a
// failure with error(unknown) when the action throws (reported as Jason does).
IaResult call_internal_action(Agent& agent, const Term& literal, std::uint32_t offset,
                              Bindings& env, Intention* intention, SourcePos pos);

// A source that yields a single solution computed by `fn` on its first call.
std::unique_ptr<SolutionSource> single_solution(std::function<bool(Bindings&)> fn);

}  // namespace teamd
