// The checks of Jason 3.3's test_assert API, with teamd's own messages, and the end of a
// test: its goal achieved (finished), failed (plan_failed), or an assertion failed.
#include "cli/test_actions.h"

#include <algorithm>
#include <cmath>

#include "agent/agent.h"
#include "agent/internal_action.h"
#include "logic/unify.h"
#include "terms/term_order.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string type_of(const Term& t) {
  if (t.is_number()) return "number";
  if (t.is_string()) return "string";
  if (t.is_var()) return "unbound variable";
  if (t.is_list()) return "list";
  if (t.is_atom()) return "atom";
  return "structure";
}

// Printed, with its type when the texts alone would not tell the two apart.
std::pair<std::string, std::string> shown(const Term& a, const Term& b) {
  std::string x = to_string(a);
  std::string y = to_string(b);
  if (x == y) {
    x += " (" + type_of(a) + ")";
    y += " (" + type_of(b) + ")";
  }
  return {x, y};
}

// The highest variable slot in a standalone term, or -1.
long max_var(const Term& t) {
  if (t.is_var()) return static_cast<long>(t.var_index());
  long m = -1;
  if (t.is_cons()) return std::max(max_var(t.head()), max_var(t.tail()));
  if (t.is_structure()) {
    for (const Term& a : t.args()) m = std::max(m, max_var(a));
    m = std::max(m, max_var(t.annots()));
  }
  return m;
}

bool contains(const Term& list, const Term& item) {
  for (const Term& element : list_items(list))
    if (equal_terms(element, item)) return true;
  return false;
}

// assert_contains as Jason's .member: an item with variables matches a member it unifies
// with (both sides standalone parts of one resolved assertion, so sharing its slots).
bool member(const Term& assertion, const Term& list, const Term& item) {
  if (item.is_ground()) return contains(list, item);
  Bindings env;
  env.allocate(static_cast<std::uint32_t>(max_var(assertion) + 1));
  for (const Term& element : list_items(list)) {
    const Bindings::Mark mark = env.mark();
    if (unify(item, 0, element, 0, env)) return true;
    env.undo(mark);
  }
  return false;
}

// Jason compares lists as sets of members (order and repetitions do not count).
bool equals(const Term& a, const Term& b) {
  if (a.is_list() && b.is_list()) {
    for (const Term& x : list_items(a))
      if (!contains(b, x)) return false;
    for (const Term& y : list_items(b))
      if (!contains(a, y)) return false;
    return true;
  }
  return equal_terms(a, b);
}

// An empty string when the assertion holds, else why not.
std::string check(const Term& assertion) {
  const std::string name(atom_name(assertion.functor()));
  const auto args = assertion.args();
  auto numbers = [&](std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (!args[i].is_number()) return false;
    return true;
  };
  auto needs_numbers = [&]() {
    std::string got;
    for (const Term& a : args) got += (got.empty() ? "" : ", ") + to_string(a);
    return "needs numbers, got " + got;
  };
  if (name == "assert_equals" && args.size() == 2) {
    if (equals(args[0], args[1])) return "";
    auto [e, a] = shown(args[0], args[1]);
    return "expected " + e + " but got " + a;
  }
  if (name == "assert_equals" && args.size() == 3) {
    if (!numbers(3)) return needs_numbers();
    const double e = args[0].number_value(), a = args[1].number_value(), t = args[2].number_value();
    if (a >= e - t && a <= e + t) return "";
    return "expected " + to_string(args[0]) + " +/- " + to_string(args[2]) + " but got " +
           to_string(args[1]);
  }
  if (name == "assert_not_equals") {
    if (!equals(args[0], args[1])) return "";
    return "expected something other than " + to_string(args[0]) + " but got " + to_string(args[1]);
  }
  if (name == "assert_contains" || name == "assert_not_contains") {
    if (!args[0].is_list())
      return "needs a list, got " + to_string(args[0]) + " (" + type_of(args[0]) + ")";
    const bool in = member(assertion, args[0], args[1]);
    if (name == "assert_contains")
      return in ? "" : "expected " + to_string(args[0]) + " to contain " + to_string(args[1]);
    return in ? "expected " + to_string(args[0]) + " not to contain " + to_string(args[1]) : "";
  }
  if (name == "assert_greater_than" || name == "assert_greater_than_equals") {
    if (!numbers(2)) return needs_numbers();
    const bool strict = name == "assert_greater_than";
    const double x = args[0].number_value(), y = args[1].number_value();
    if (strict ? x > y : x >= y) return "";
    return "expected " + to_string(args[0]) + (strict ? " > " : " >= ") + to_string(args[1]);
  }
  if (name == "assert_between") {
    if (!numbers(3)) return needs_numbers();
    const double x = args[0].number_value(), lo = args[1].number_value(),
                 hi = args[2].number_value();
    if (x >= lo && x <= hi) return "";
    return "expected " + to_string(args[1]) + " <= " + to_string(args[0]) +
           " <= " + to_string(args[2]);
  }
  return "unknown assertion " + to_string(assertion);
}

bool is_assertion(AtomId functor) {
  const std::string_view name = atom_name(functor);
  return name.starts_with("assert_") || name == "force_pass" || name == "force_failure";
}

// Where the assertion was called: the step below the assertion's plan on the intention.
SourcePos caller_pos(Intention* intention) {
  if (!intention) return {};
  auto& stack = intention->stack;
  for (std::size_t i = stack.size(); i-- > 0;) {
    const Trigger& t = stack[i]->trigger;
    if (t.op != TriggerOp::add || t.type != TriggerType::achieve ||
        !is_assertion(t.literal.functor()))
      continue;
    if (i == 0) return stack[i]->plan ? stack[i]->plan->pos : SourcePos{};
    IntendedMeans& caller = *stack[i - 1];
    if (const Step* step = caller.current_step()) return step->pos;
    return caller.plan ? caller.plan->pos : SourcePos{};
  }
  return {};
}

// In a -! plan, the step that failed: the current step of the intended means just below
// the -! plan (the failure event of a goal without plans carries no code_line).
SourcePos failed_step_pos(Intention* intention) {
  if (!intention || intention->stack.size() < 2) return {};
  IntendedMeans& handler = *intention->stack.back();
  if (!handler.handles_failure_at) return {};
  const std::size_t below = intention->stack.size() - 2;
  if (below <= *handler.handles_failure_at) return {};
  IntendedMeans& failed = *intention->stack[below];
  if (const Step* step = failed.current_step()) return step->pos;
  return {};
}

// Records the first end of the test and stops its run.
void end(TestRecord& record, TestRecord::End how, std::string message, SourcePos pos) {
  std::function<void()> stop;
  {
    std::lock_guard lock(record.mutex);
    if (record.end != TestRecord::End::none) return;
    record.end = how;
    record.message = std::move(message);
    if (pos.file != atoms::nil) record.file = std::string(atom_name(pos.file));
    record.line = pos.line;
    stop = record.stop;
  }
  if (stop) stop();
}

IaResult assertion_failed(IaCall& call, TestRecord& record, const Term& assertion,
                          const std::string& why) {
  const std::string message = std::string(atom_name(assertion.functor())) + ": " + why;
  end(record, TestRecord::End::failed, message, caller_pos(call.intention()));
  return IaResult::fail(Failure{intern("assertion_failed"), message, {}});
}

IaResult passed(TestRecord& record) {
  std::lock_guard lock(record.mutex);
  ++record.assertions;
  return IaResult::success();
}

}  // namespace

void register_test_actions(IaRegistry& registry, TestRecord& record) {
  registry.add("teamd_test.check", [&record](IaCall& call) {
    const Term assertion = call.arg(0);
    const std::string why = check(assertion);
    if (!why.empty()) return assertion_failed(call, record, assertion, why);
    return passed(record);
  });
  registry.add("teamd_test.passed", [&record](IaCall&) { return passed(record); });
  registry.add("teamd_test.failed", [&record](IaCall& call) {
    const Term assertion = call.arg(0);
    const std::string name(atom_name(assertion.functor()));
    std::string why;
    if (name == "assert_true") why = "expected " + to_string(assertion.arg(0)) + " to hold";
    if (name == "assert_false") why = "expected " + to_string(assertion.arg(0)) + " not to hold";
    if (name == "force_failure") {
      const Term& m = assertion.arg(0);
      why = m.is_string() ? std::string(m.string_value()) : to_string(m);
    }
    return assertion_failed(call, record, assertion, why);
  });
  registry.add("teamd_test.finished", [&record](IaCall&) {
    end(record, TestRecord::End::passed, "", {});
    return IaResult::success();
  });
  // In the driver's -! plan: Error and the failure event's other annotations.
  registry.add("teamd_test.plan_failed", [&record](IaCall& call) {
    const Term error = call.arg(0);
    std::string message;
    SourcePos pos;
    std::string file;
    for (const Term& a : list_items(call.arg(1))) {
      if (!a.is_structure() || a.arity() != 1) continue;
      const std::string_view f = atom_name(a.functor());
      const Term& v = a.arg(0);
      if (f == "error_msg" && v.is_string()) message = std::string(v.string_value());
      if (f == "code_line" && v.is_number())
        pos.line = static_cast<std::uint32_t>(v.number_value());
      if (f == "code_src" && v.is_string()) pos.file = intern(v.string_value());
    }
    if (pos.line == 0) pos = failed_step_pos(call.intention());
    std::string text = "the plan failed (" + to_string(error) + ")";
    if (!message.empty()) text += ": " + message;
    end(record, TestRecord::End::failed, text, pos);
    return IaResult::success();
  });
}

}  // namespace teamd
