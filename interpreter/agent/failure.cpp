// Goal failure as Jason handles it: the -!g event of the nearest goal that has a failure
// plan, with error annotations; otherwise the intention is dropped with Jason's warning.
#include <algorithm>

#include "agent/budgets.h"
#include "agent/plan_text.h"
#include "agent/reasoning_cycle.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term annot(std::string_view functor, Term value) {
  return Term::structure(intern(functor), {std::move(value)});
}

bool has_annot_functor(const Term& annots, AtomId functor) {
  for (const Term* c = &annots; c->is_cons(); c = &c->tail())
    if (c->head().functor() == functor) return true;
  return false;
}

// At most 2,000 bytes of a term's text in an error report (cut at a character boundary): a
// runaway's 64 MiB string printed whole took longer than the runaway (issue 14).
constexpr std::size_t max_shown = 2000;
std::string shown(std::string text, const char* more = nullptr) {
  if (text.size() <= max_shown && !more) return text;
  std::size_t cut = std::min(max_shown, text.size());
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
    --cut;
  const std::size_t size = text.size();
  text.resize(cut);
  return text + "... (" + (more ? std::string(more) : std::to_string(size) + " bytes") + ")";
}

// A term's text for a report: printing stops soon after 2,000 bytes, so a term that shares
// its parts (2^64 nodes to walk in 64 in memory) is reported in time too.
template <typename Printed>
std::string shown_term(const Printed& t, std::uint32_t nodes) {
  std::string text;
  bool cut = false;
  {
    PrintCap cap(max_shown + 1);
    text = to_string(t);
    cut = cap.cut();
  }
  if (!cut) return shown(std::move(text));
  const std::string n = nodes == Term::max_size ? "more than " + std::to_string(Term::max_size)
                                                : std::to_string(nodes);
  return shown(std::move(text), ("a term of " + n + " nodes").c_str());
}

// Jason's Intention.toString: "intention N: " and one line per intended means, top first.
std::string describe(Intention& intention) {
  PrintCap cap(max_shown + 1);  // each term's text (trigger, unifier) cut there
  std::string out = "intention " + std::to_string(intention.id) + ": ";
  for (auto it = intention.stack.rbegin(); it != intention.stack.rend(); ++it)
    out += "\n    " + shown(jason_means_text(**it));
  return out + "\n";
}

}  // namespace

Term add_failure_annots(const Term& literal, const Failure& failure, const Term& code,
                        const SourcePos& pos) {
  Term annots = literal.annots();
  const AtomId error = failure.error == atoms::nil ? intern("unknown") : failure.error;
  annots = add_annot(annots, annot("error", Term::atom(error)));
  annots = add_annot(annots, annot("error_msg", Term::string(failure.message)));
  for (const Term& extra : failure.annots) annots = add_annot(annots, extra);
  if (!has_annot_functor(annots, atoms::code_src) && pos.file != atoms::nil)
    annots = add_annot(annots, annot("code_src", Term::string(atom_name(pos.file))));
  if (!has_annot_functor(annots, atoms::code_line) && pos.line > 0)
    annots = add_annot(annots, annot("code_line", Term::number(pos.line)));
  if (!has_annot_functor(annots, atoms::code) && !code.is_nil())
    annots = add_annot(annots, annot("code", code));
  return with_annots(literal, annots);
}

// The failed step's code and position (Jason's code and code_line annotations), and its
// file as Jason names it (code_src) added to the failure unless it names one already.
FailedStep ReasoningCycle::failed_step_of(IntendedMeans& top, Failure& failure) {
  FailedStep failed;
  if (const Step* step = top.current_step()) {
    failed.code = resolve(step->term, 0, top.env);
    failed.pos = step->pos;
  }
  if (failed.pos.file != atoms::nil && top.plan &&
      !has_annot_functor(Term::list(failure.annots), atoms::code_src))
    failure.annots.push_back(
        annot("code_src", Term::string(jason_source_url(*top.plan, failed.pos.file))));
  return failed;
}

// Jason's findEventForFailure: the depth of the nearest goal below the failure that has a
// failure plan (-!g of an achieve goal, -?g of a test goal); none when no goal has one.
std::optional<std::size_t> ReasoningCycle::failure_goal_depth(const Intention& intention) {
  const auto& stack = intention.stack;
  const IntendedMeans& top = *stack.back();
  // A failure inside a -!g plan is handled below the +!g it was handling.
  std::ptrdiff_t start = static_cast<std::ptrdiff_t>(stack.size()) - 1;
  if (top.handles_failure_at) start = static_cast<std::ptrdiff_t>(*top.handles_failure_at) - 1;
  const std::ptrdiff_t lowest =
      intention.fork ? static_cast<std::ptrdiff_t>(intention.fork_depth) : 0;
  for (std::ptrdiff_t d = start; d >= lowest; --d) {
    const IntendedMeans& means = *stack[static_cast<std::size_t>(d)];
    const Trigger& t = means.trigger;
    if (means.handles_failure_at && t.op == TriggerOp::remove) {
      // A failure deeper inside a -!g plan: also handled below that +!g (else the same -!g
      // plan ran again, failed again, for ever: issue 14, intention_too_deep).
      d = static_cast<std::ptrdiff_t>(*means.handles_failure_at);
      continue;
    }
    if (t.op != TriggerOp::add || t.type == TriggerType::belief) continue;
    if (!agent_.plans().has_candidates(TriggerOp::remove, t.type, t.literal) &&
        !(agent_.plans().has_subplans() &&
          has_scoped_plan(intention, Trigger{TriggerOp::remove, t.type, t.literal})))
      continue;
    return static_cast<std::size_t>(d);
  }
  return std::nullopt;
}

// No failure plan: Jason's warning "No failure event was generated for ..." with the
// intention, the error itself, then the intention goes (a budget's error is reported).
void ReasoningCycle::drop_unhandled_failure(const IntentionPtr& intention, const Failure& failure,
                                            const FailedStep& failed) {
  const IntendedMeans& top = *intention->stack.back();
  Trigger reported = top.trigger;
  reported.literal = add_failure_annots(reported.literal, failure, failed.code, failed.pos);
  agent_.print("No failure event was generated for " +
               shown_term(reported, reported.literal.size()) + "\n" + describe(*intention));
  const Term& code = failed.code;
  if (!failure.message.empty() && failure.error != intern("test_goal_failed") &&
      failure.error != intern("constraint_failed"))
    agent_.print((code.is_literal() && is_internal_action_name(code.functor())
                      ? "Error in internal action '"
                      : "Error in '") +
                 shown_term(code, code.size()) + "'" +
                 (top.plan ? " (" + jason_position(*top.plan, failed.pos) + ")" : std::string()) +
                 ": " + shown(failure.message));
  if (auto budget = budget_of(failure)) agent_.host().budget_exceeded(agent_, *budget);
  agent_.drop_intention(intention);
}

void ReasoningCycle::generate_goal_deletion(const IntentionPtr& intention, Failure failure) {
  auto& stack = intention->stack;
  if (stack.empty()) {
    agent_.drop_intention(intention);
    return;
  }
  IntendedMeans& top = *stack.back();
  const Trigger failed_goal = top.trigger;  // the goal-state events below name it
  const Term reason = Term::atom(failure.error == atoms::nil ? intern("unknown") : failure.error);
  const FailedStep failed = failed_step_of(top, failure);
  if (const std::optional<std::size_t> d = failure_goal_depth(*intention)) {
    const Trigger& t = stack[*d]->trigger;
    Event event{Trigger{TriggerOp::remove, t.type,
                        add_failure_annots(t.literal, failure, failed.code, failed.pos)},
                intention, false, *d};
    agent_.push_event(std::move(event));
    intention->state = IntentionState::waiting_event;
    agent_.goal_state(failed_goal, "failed", reason);
    agent_.goal_state(failed_goal, "executing", Term::atom("has_failure_plan"));
    return;
  }
  if (agent_.plans().has_goal_state_plans() && !intention->fork) [[unlikely]] {
    // Jason's goal listener: no failure plan, so the goal finishes and each goal below it
    // in the intention fails and finishes.
    agent_.goal_state(failed_goal, "failed", reason);
    agent_.goal_state(failed_goal, "finished");
    for (std::size_t d = stack.size() - 1; d-- > 0;) {
      agent_.goal_state(stack[d]->trigger, "failed");
      agent_.goal_state(stack[d]->trigger, "finished");
    }
  }
  if (intention->fork) {
    fail_fork_branch(intention, std::move(failure));
    return;
  }
  drop_unhandled_failure(intention, failure, failed);
}

// Jason's goal-state events of a goal with no plan: it failed; it goes on in a failure plan
// or finishes with its intention.
void ReasoningCycle::goal_states_of_unplanned_goal(const Event& event, bool relevant) {
  const Trigger& trigger = event.trigger;
  const Term reason = Term::atom(relevant ? "no_applicable" : "no_relevant");
  auto has_failure_plan = [&](const Trigger& t) {
    return t.op == TriggerOp::add && t.type == TriggerType::achieve &&
           agent_.plans().has_candidates(TriggerOp::remove, TriggerType::achieve, t.literal);
  };
  bool handled = has_failure_plan(trigger);
  if (event.intention)
    for (const auto& means : event.intention->stack)
      handled = handled || has_failure_plan(means->trigger);
  agent_.goal_state(trigger, "failed", reason);
  if (handled) {
    agent_.goal_state(trigger, "executing", Term::atom("has_failure_plan"));
  } else {
    agent_.goal_state(trigger, "finished");
    if (event.intention)
      for (auto it = event.intention->stack.rbegin(); it != event.intention->stack.rend(); ++it) {
        agent_.goal_state((*it)->trigger, "failed");
        agent_.goal_state((*it)->trigger, "finished");
      }
  }
}

// An achievement goal with no relevant or applicable plan: the goal's own failure plan
// handles it first, then those of the goals below it; with none, Jason's report, and the
// intention goes.
void ReasoningCycle::fail_unplanned_goal(Event& event, bool relevant) {
  const Trigger& trigger = event.trigger;
  const std::string kind = relevant ? "applicable" : "relevant";
  const std::string message =
      "Found a goal for which there is no " + kind + " plan: " + to_string(trigger);
  Failure failure{intern(relevant ? "no_applicable" : "no_relevant"), message, {}};
  if (agent_.plans().has_candidates(TriggerOp::remove, TriggerType::achieve, trigger.literal)) {
    const std::size_t depth = event.intention ? event.intention->stack.size() : 0;
    Event failure_event{Trigger{TriggerOp::remove, TriggerType::achieve,
                                add_failure_annots(trigger.literal, failure, trigger.literal, {})},
                        event.intention, false, depth};
    if (event.intention) event.intention->state = IntentionState::waiting_event;
    agent_.push_event(std::move(failure_event));
    return;
  }
  if (!event.intention) {
    agent_.print("No fail event was generated for " + to_string(trigger));
    agent_.print(message);
    return;
  }
  state_.current = event.intention;
  event.intention->state = IntentionState::running;
  // Search the intention below the goal; report as Jason does when none handles it.
  IntentionPtr intention = event.intention;
  for (std::ptrdiff_t d = static_cast<std::ptrdiff_t>(intention->stack.size()) - 1; d >= 0; --d) {
    IntendedMeans& means = *intention->stack[static_cast<std::size_t>(d)];
    if (means.trigger.op != TriggerOp::add || means.trigger.type != TriggerType::achieve) continue;
    if (!agent_.plans().has_candidates(TriggerOp::remove, TriggerType::achieve,
                                       means.trigger.literal))
      continue;
    agent_.push_event(
        Event{Trigger{TriggerOp::remove, TriggerType::achieve,
                      add_failure_annots(means.trigger.literal, failure, trigger.literal, {})},
              intention, false, static_cast<std::size_t>(d)});
    intention->state = IntentionState::waiting_event;
    return;
  }
  agent_.print("No fail event was generated for " + to_string(trigger) + "\n" +
               describe(*intention));
  agent_.print(message);
  agent_.drop_intention(intention);
}

void ReasoningCycle::handle_no_option(Event& event, bool relevant) {
  const Trigger& trigger = event.trigger;
  if (trigger.type == TriggerType::achieve && trigger.op == TriggerOp::add) {
    if (agent_.plans().has_goal_state_plans()) [[unlikely]]
      goal_states_of_unplanned_goal(event, relevant);
    fail_unplanned_goal(event, relevant);
    return;
  }
  if (trigger.type == TriggerType::test && event.intention) {
    event.intention->state = IntentionState::running;
    generate_goal_deletion(
        event.intention,
        Failure{
            intern("test_goal_failed"), "Failed to test '" + to_string(trigger.literal) + "'", {}});
    return;
  }
  if (event.intention) {
    // A belief change from a plan with no plan for it: the intention just goes on.
    if (trigger.op == TriggerOp::remove && trigger.type == TriggerType::achieve) {
      agent_.print("Could not finish intention: " + describe(*event.intention));
      agent_.drop_intention(event.intention);
      return;
    }
    agent_.requeue(event.intention);
  }
  // An external event nobody handles is discarded.
}

}  // namespace teamd
