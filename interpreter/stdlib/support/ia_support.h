// Helpers shared by the standard internal actions: arguments as Jason's prepareArguments
// gives them (bindings applied, arithmetic evaluated, free variables still linked to the
// caller), unification in Jason's argument order, Jason's error messages, and solution
// sources for backtracking actions. Thread: the calling agent's only.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "agent/internal_action.h"
#include "terms/term.h"

namespace teamd::stdlib {

// Argument i with the caller's bindings applied (Jason's capply): free variables stay the
// caller's (as absolute slots, to be used at offset 0 in call.env()).
Term arg_value(const IaCall& call, std::size_t i);

// Jason's un.unifies(args[i], value): the argument is the pattern (its annotations must be
// a subset of the value's). `value` is a term from arg_value (offset 0).
bool unify_arg(const IaCall& call, std::size_t i, const Term& value);
// Jason's un.unifies(value, args[i]): the value is the pattern.
bool unify_value(const IaCall& call, const Term& value, std::size_t i);
// As unify_arg, for a standalone term (a parsed one, say): its variables get fresh slots.
bool unify_arg_standalone(const IaCall& call, std::size_t i, const Term& value);

// The same two unifications from inside a SolutionSource, which outlives its IaCall.
struct ArgRef {
  Term term;  // the raw argument
  std::uint32_t offset = 0;
};
ArgRef arg_ref(const IaCall& call, std::size_t i);
bool unify_ref(Bindings& env, const ArgRef& arg, const Term& value);        // arg first
bool unify_ref_value(Bindings& env, const Term& value, const ArgRef& arg);  // value first

// JasonException.createWrongArgument: "Wrong argument for internal action 'NAME': reason".
IaResult wrong_argument(std::string_view action, std::string_view reason);
// JasonException.createWrongArgumentNb, when the call's arity is outside [min, max].
std::optional<IaResult> check_arity(const IaCall& call, std::string_view action, std::size_t min,
                                    std::size_t max);
// A Java runtime exception inside an action (index out of range, bad cast ...): Jason
// reports it as error(unknown) with an empty error_msg.
IaResult java_exception();
// A JasonException with the default error id, internal_action.
IaResult jason_exception(std::string message);

inline IaResult truth(bool holds) { return holds ? IaResult::success() : IaResult::fail(); }

// Jason's isNumeric: numbers and arithmetic expressions not yet evaluable.
bool is_numeric(const Term& t);
// Jason's (int) cast of a number: truncation toward zero, saturating like Java.
int java_int(double value);
// The text Jason uses for a term given where a string is expected: a string's content,
// otherwise its printed form.
std::string plain_text(const Term& t);

// A source whose next() calls `step` until it reports no more solutions.
std::unique_ptr<SolutionSource> generator(std::function<bool(Bindings&)> step);

// Java strings are UTF-16: lengths and indices count UTF-16 units.
std::u16string to_java(std::string_view utf8);
std::string from_java(std::u16string_view utf16);

}  // namespace teamd::stdlib
