// C++ internal actions for embedding programs and libraries (teamwork.cover ...): one
// function per action, registered by name before agents run, called on the agent's thread.
#pragma once

#include <teamd/clock.h>
#include <teamd/term.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace teamd {

// One call of the action: its arguments in the caller's bindings. Thread: the caller's.
class ActionCall {
 public:
  virtual std::size_t arity() const = 0;
  // The argument with the caller's bindings applied (arithmetic evaluated).
  virtual Term arg(std::size_t i) const = 0;
  // Unifies argument i with a term of the action's making (its variables are fresh).
  virtual bool unify_arg(std::size_t i, const Term& value) = 0;
  virtual const std::string& agent_name() const = 0;
  // A line of the agent's output, as .print writes it.
  virtual void print(std::string_view line) = 0;
  virtual const Clock& clock() const = 0;

 protected:
  ~ActionCall() = default;
};

class ActionResult {
 public:
  enum class Kind { succeeded, failed, error };

  static ActionResult success() { return ActionResult(Kind::succeeded, "", ""); }
  // Plain failure: Jason's error(ia_failed).
  static ActionResult fail() { return ActionResult(Kind::failed, "", ""); }
  static ActionResult truth(bool holds) { return holds ? success() : fail(); }
  // Failure with Jason's error(Type) and error_msg(Message).
  static ActionResult error(std::string message, std::string type = "internal_action") {
    return ActionResult(Kind::error, std::move(message), std::move(type));
  }
  // Jason's messages for a wrong argument and a wrong number of arguments.
  static ActionResult wrong_argument(std::string_view action, std::string_view reason);
  static std::optional<ActionResult> check_arity(const ActionCall& call, std::string_view action,
                                                 std::size_t min, std::size_t max);

  Kind kind() const { return kind_; }
  const std::string& message() const { return message_; }
  const std::string& error_type() const { return type_; }

 private:
  ActionResult(Kind kind, std::string message, std::string type)
      : kind_(kind), message_(std::move(message)), type_(std::move(type)) {}
  Kind kind_;
  std::string message_, type_;
};

using CppAction = std::function<ActionResult(ActionCall&)>;

// Where actions are registered (Mas::internal_actions()). Not thread-safe: fill it before
// agents run.
class ActionRegistry {
 public:
  virtual void add(std::string_view name, CppAction action) = 0;

 protected:
  ~ActionRegistry() = default;
};

}  // namespace teamd
