// ExecInt: one step of an intention, one small function per kind of body formula.
#include <algorithm>

#include "agent/budgets.h"
#include "agent/plan_text.h"
#include "agent/reasoning_cycle.h"
#include "logic/arith.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "terms/annotated_var.h"
#include "terms/plan_term.h"
#include "terms/rule_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// The step's literal as an event or belief: resolved, with source(self) unless it names
// a source, its free variables fresh and unnamed (Jason's prepareBodyForEvent: `!p(X)`
// with X free gives the event +!p(_23), which the plan receiving it prints so).
Term prepare_literal(const Term& term, const Bindings& env) {
  static const Term self_only = Term::list({source_self()});
  auto d = env.deref(term, 0);
  // The common case: a literal written without annotations gets [source(self)] directly.
  if ((d.term->is_structure() && !d.term->has_annots()) ||
      (d.term->is_atom() && !d.term->is_nil())) {
    Term literal = resolve_with_annots(*d.term, d.offset, env, self_only);
    return literal.is_ground() ? literal : with_unnamed_vars(literal);
  }
  Term literal = resolve(term, 0, env);
  if (!literal.is_literal()) return literal;
  literal = with_source_self(literal);
  return literal.is_ground() ? literal : with_unnamed_vars(literal);
}

// Jason's findBel before -b: the first belief the pattern (with source(self) when it names
// no source) unifies with binds the pattern's free variables, so `-b(X, From)` gives X, From.
void bind_from_belief(const BeliefBase& beliefs, const Term& raw, Bindings& env) {
  if (!raw.is_structure()) return;
  const Term pattern = has_source(raw) ? raw : with_source_self(raw);
  const BeliefSnapshot candidates = beliefs.candidates(pattern);
  if (!candidates) return;
  for (const BeliefPtr& belief : *candidates) {
    if (belief->is_rule()) continue;
    const Bindings::Mark mark = env.mark();
    if (unify(pattern, 0, belief->literal, 0, env)) return;
    env.undo(mark);
  }
}

Failure failure(std::string_view error, std::string message) {
  return Failure{intern(error), std::move(message), {}};
}

// A while/for about to start one more iteration: true (and the intention failed) when that
// would pass AgentSettings::max_loop_iterations.
Failure loop_limit_failure(const Step& step, std::size_t limit) {
  return failure("loop_limit", std::string(step.kind == StepKind::while_ ? "while" : "for") +
                                   " loop at " + to_string(step.pos) + " exceeded " +
                                   std::to_string(limit) + " iterations (max_loop_iterations)");
}

// Jason's SourceInfo of a step, "file:a.asl:8", as its error messages begin.
std::string step_position_text(const IntendedMeans& means, const Step& step) {
  if (means.plan) return jason_position(*means.plan, step.pos);
  return std::string(atom_name(step.pos.file)) + ":" + std::to_string(step.pos.line);
}

}  // namespace

bool ReasoningCycle::execute_step(const IntentionPtr& intention) {
  IntendedMeans* means = intention->top();
  if (!means) return true;
  const Step* step = means->current_step();
  if (!step) return true;  // finished plan: ClrInt pops it
  if (auto too_big = step_term_too_big(*step, means->env, agent_.settings().max_term_size))
      [[unlikely]] {
    generate_goal_deletion(intention, std::move(*too_big));
    return false;
  }
  switch (step->kind) {
    case StepKind::action:
      return run_action(intention, *means, *step);
    case StepKind::internal_action:
      return run_internal_action(intention, *means, *step);
    case StepKind::achieve:
      return run_achieve(intention, *means, *step);
    case StepKind::achieve_new_focus:
      return run_achieve_new_focus(intention, *means, *step);
    case StepKind::test:
      return run_test(intention, *means, *step);
    case StepKind::add_belief:
    case StepKind::add_belief_front:
    case StepKind::add_belief_end:
    case StepKind::add_belief_new_focus:
      return run_add_belief(intention, *means, *step);
    case StepKind::remove_belief:
    case StepKind::remove_belief_new_focus:
      return run_remove_belief(intention, *means, *step);
    case StepKind::replace_belief:
      return run_replace_belief(intention, *means, *step);
    case StepKind::constraint:
      return run_constraint(intention, *means, *step);
    case StepKind::if_:
      return run_if(*means, *step);
    case StepKind::while_:
      return run_while(intention, *means, *step);
    case StepKind::for_:
      return run_for(intention, *means, *step);
    case StepKind::fork_and:
    case StepKind::fork_or:
      return run_fork(intention, *means, *step);
  }
  return true;
}

bool ReasoningCycle::run_action(const IntentionPtr& intention, IntendedMeans& means,
                                const Step& step) {
  if (step.term.is_var()) return run_variable_step(intention, means, step);
  Term action;
  if (step.term.is_expr()) [[unlikely]] {
    // An arithmetic function as a body formula (`math.median(L);`), which Jason accepts:
    // when it cannot be evaluated Jason reports the error and runs it as an environment
    // action; when it can, its value is no formula (Jason 3.3.2 throws there and resets
    // the agent): the goal fails.
    const std::string where =
        std::string(atom_name(step.pos.file)) + ":" + std::to_string(step.pos.line);
    auto value = evaluate(step.term, 0, means.env, &agent_);
    if (value.ok()) {
      generate_goal_deletion(intention,
                             failure("body_formula_not_literal",
                                     where + ": '" + to_string(step.term) + "' is the number " +
                                         to_string(Term::number(*value)) + ", not a body formula"));
      return false;
    }
    std::vector<Term> args;
    for (const Term& operand : step.term.operands()) args.push_back(resolve(operand, 0, means.env));
    action = Term::structure(step.term.function(), std::move(args));
    agent_.host().output(
        agent_, "Error in '" + to_string(action) + "' (" + where + ") -- " + value.error().message);
  } else {
    action = resolve(step.term, 0, means.env);
  }
  const std::uint64_t token = agent_.suspend(*intention, IntentionState::waiting_action);
  const std::uint64_t id = intention->id;
  Agent& agent = agent_;
  agent_.host().execute_action(agent_, action, [&agent, id, token](ActionOutcome outcome) {
    agent.post_task([id, token, outcome = std::move(outcome)](Agent& a) {
      if (outcome.succeeded) {
        a.resume(id, token);
      } else {
        Failure f{intern("action_failed"), outcome.reason, {}};
        if (!outcome.failure_term.is_nil()) f.annots.push_back(outcome.failure_term);
        a.fail_suspended(id, token, std::move(f));
      }
    });
  });
  return false;
}

// Jason: a variable as a body formula runs what it is bound to (an internal action or an
// environment action); unbound it fails with body_var_without_value, bound to a number or
// a string with body_var_not_literal.
bool ReasoningCycle::run_variable_step(const IntentionPtr& intention, IntendedMeans& means,
                                       const Step& step) {
  const auto bound = means.env.deref(step.term, 0);
  const Term value = *bound.term;
  const std::uint32_t offset = bound.offset;
  const std::string where = step_position_text(means, step);
  if (value.is_var()) {
    generate_goal_deletion(
        intention, failure("body_var_without_value",
                           where + ": Variable '" + to_string(step.term) + "' must be ground."));
    return false;
  }
  // Bound to a formula taken from a plan term ({H; R} = Body; H): !g, ?g, +b ... run as written.
  if (is_step_term(value) && value.arg(0).is_atom()) {
    Step formula = step;
    formula.kind = step_kind_of_prefix(atom_name(value.arg(0).atom_id()));
    formula.term = instantiate(value.arg(1), offset, means.env);
    switch (formula.kind) {
      case StepKind::achieve:
        return run_achieve(intention, means, formula);
      case StepKind::achieve_new_focus:
        return run_achieve_new_focus(intention, means, formula);
      case StepKind::test:
        return run_test(intention, means, formula);
      case StepKind::add_belief:
      case StepKind::add_belief_front:
      case StepKind::add_belief_end:
      case StepKind::add_belief_new_focus:
        return run_add_belief(intention, means, formula);
      case StepKind::remove_belief:
      case StepKind::remove_belief_new_focus:
        return run_remove_belief(intention, means, formula);
      case StepKind::replace_belief:
        return run_replace_belief(intention, means, formula);
      default:
        break;
    }
  }
  if (!value.is_literal()) {
    generate_goal_deletion(
        intention,
        failure("body_var_not_literal", where + ": Variable '" + to_string(step.term) +
                                            "' must be a Literal and not '" + to_string(value) +
                                            "' to be used in '" + to_string(step.term) + "'."));
    return false;
  }
  if (is_internal_action_name(value.functor()))
    return finish_internal_action(
        intention, means,
        call_internal_action(agent_, value, offset, means.env, intention.get(), step.pos));
  Step action = step;
  action.term = resolve(value, offset, means.env);
  return run_action(intention, means, action);
}

bool ReasoningCycle::run_internal_action(const IntentionPtr& intention, IntendedMeans& means,
                                         const Step& step) {
  return finish_internal_action(
      intention, means,
      call_internal_action(agent_, step.term, 0, means.env, intention.get(), step.pos));
}

bool ReasoningCycle::finish_internal_action(const IntentionPtr& intention, IntendedMeans& means,
                                            IaResult result) {
  switch (result.kind()) {
    case IaResult::Kind::succeeded:
      break;
    case IaResult::Kind::solutions:
      if (!result.source()->next(means.env)) {
        auto e = result.source()->error();
        generate_goal_deletion(
            intention, e ? failure("internal_action", e->message) : failure("ia_failed", ""));
        return false;
      }
      break;
    case IaResult::Kind::failed:
      generate_goal_deletion(intention, result.failure());
      return false;
    case IaResult::Kind::suspended:
      return false;
  }
  // The action may have changed the intention (.succeed_goal, .drop_intention ...): the
  // step that is done is the current top's.
  if (intention->state != IntentionState::running) return false;
  if (IntendedMeans* top = intention->top()) top->advance();
  return true;
}

bool ReasoningCycle::run_achieve(const IntentionPtr& intention, IntendedMeans& means,
                                 const Step& step) {
  Term goal = prepare_literal(step.term, means.env);
  if (!goal.is_literal()) {
    generate_goal_deletion(
        intention, failure("body_var_without_value", to_string(step.pos) + ": the goal " +
                                                         to_string(goal) + " is not a literal"));
    return false;
  }
  if (event_queue_full(intention)) return false;
  // More annotations than source(self): one may be hard_deadline(Ms).
  if (goal.annots().is_cons() && goal.annots().tail().is_cons()) [[unlikely]]
    agent_.schedule_hard_deadline(intention, goal);
  agent_.push_event(
      Event{Trigger{TriggerOp::add, TriggerType::achieve, std::move(goal)}, intention, true});
  intention->state = IntentionState::waiting_event;
  return false;
}

bool ReasoningCycle::event_queue_full(const IntentionPtr& intention) {
  if (state_.events.size() < agent_.settings().max_events) return false;
  generate_goal_deletion(
      intention,
      failure("event_queue_full", "more than " + std::to_string(agent_.settings().max_events) +
                                      " pending events (max_events)"));
  return true;
}

bool ReasoningCycle::run_achieve_new_focus(const IntentionPtr& intention, IntendedMeans& means,
                                           const Step& step) {
  if (event_queue_full(intention)) return false;
  if (state_.intentions.size() >= agent_.settings().max_intentions) {  // an `!!` bomb
    generate_goal_deletion(
        intention,
        failure("intention_limit", "more than " + std::to_string(agent_.settings().max_intentions) +
                                       " intentions (max_intentions)"));
    return false;
  }
  Term goal = prepare_literal(step.term, means.env);
  if (goal.annots().is_cons() && goal.annots().tail().is_cons()) [[unlikely]]
    agent_.schedule_hard_deadline(nullptr, goal);
  agent_.add_external_event(Trigger{TriggerOp::add, TriggerType::achieve, std::move(goal)});
  means.advance();
  return true;
}

bool ReasoningCycle::run_test(const IntentionPtr& intention, IntendedMeans& means,
                              const Step& step) {
  // ?E and ?~E of a free E: Jason's "must be ground" (as a formula elsewhere, .findall or
  // if, the same variable stands for any belief).
  const Term& var = is_annotated_var(step.term) ? step.term.arg(0) : step.term;
  if (var.is_var() && means.env.deref(var, 0).term->is_var()) [[unlikely]] {
    generate_goal_deletion(intention, failure("body_var_without_value",
                                              step_position_text(means, step) + ": Variable '" +
                                                  to_string(step.term) + "' must be ground."));
    return false;
  }
  Query query(agent_, means.env, step.term, 0, agent_.settings().query_limits);
  if (query.next()) {
    means.advance();
    return true;
  }
  if (query.error()) {
    generate_goal_deletion(intention, failure("internal_action", query.error()->message));
    return false;
  }
  const Term literal = prepare_literal(step.term, means.env);
  if (literal.is_literal() &&
      agent_.plans().has_candidates(TriggerOp::add, TriggerType::test, literal)) {
    agent_.push_event(Event{Trigger{TriggerOp::add, TriggerType::test, literal}, intention, true});
    intention->state = IntentionState::waiting_event;
    return false;
  }
  generate_goal_deletion(
      intention, failure("test_goal_failed",
                         "Failed to test '" + to_string(resolve(step.term, 0, means.env)) + "'"));
  return false;
}

bool ReasoningCycle::run_add_belief(const IntentionPtr& intention, IntendedMeans& means,
                                    const Step& step) {
  if (event_queue_full(intention)) return false;
  const Term literal = prepare_literal(step.term, means.env);
  // A belief with free variables is added as it is (Jason: +t(X, 1) adds t(_, 1)).
  if (!literal.is_literal()) {
    generate_goal_deletion(intention,
                           failure("body_var_without_value",
                                   "the belief " + to_string(literal) + " is not a literal"));
    return false;
  }
  const auto where =
      step.kind == StepKind::add_belief_end ? BeliefBase::Where::back : BeliefBase::Where::front;
  means.advance();
  const bool new_focus = step.kind == StepKind::add_belief_new_focus;
  // Same focus: the intention waits until the +b event is handled; ++b never waits.
  const bool changed = agent_.add_belief(literal, where, new_focus ? nullptr : intention);
  return new_focus || !changed;
}

bool ReasoningCycle::run_remove_belief(const IntentionPtr& intention, IntendedMeans& means,
                                       const Step& step) {
  if (event_queue_full(intention)) return false;
  Term literal = prepare_literal(step.term, means.env);
  if (!literal.is_ground()) {  // only a pattern with free variables binds them first
    bind_from_belief(agent_.beliefs(), step.term, means.env);
    literal = prepare_literal(step.term, means.env);
  }
  means.advance();
  const bool new_focus = step.kind == StepKind::remove_belief_new_focus;
  const bool changed = agent_.remove_belief(literal, new_focus ? nullptr : intention);
  return new_focus || !changed;
}

bool ReasoningCycle::run_replace_belief(const IntentionPtr& intention, IntendedMeans& means,
                                        const Step& step) {
  if (event_queue_full(intention)) return false;
  const Term literal = prepare_literal(step.term, means.env);
  // A belief with free variables is added as it is (Jason: +t(X, 1) adds t(_, 1)).
  if (!literal.is_literal()) {
    generate_goal_deletion(intention,
                           failure("body_var_without_value",
                                   "the belief " + to_string(literal) + " is not a literal"));
    return false;
  }
  // -+b(1): remove b(_)[source(self)] (an external event), then add b(1) as +b does.
  std::vector<Term> anonymous;
  for (std::size_t i = 0; i < literal.arity(); ++i)
    anonymous.push_back(Term::var(static_cast<std::uint32_t>(i), atoms::anonymous));
  const Term pattern = Term::structure(literal.functor(), std::move(anonymous),
                                       Term::list({source_self()}), literal.negated());
  agent_.remove_belief(pattern, nullptr);
  means.advance();
  return !agent_.add_belief(literal, BeliefBase::Where::front, intention);
}

bool ReasoningCycle::run_constraint(const IntentionPtr& intention, IntendedMeans& means,
                                    const Step& step) {
  Query query(agent_, means.env, step.term, 0, agent_.settings().query_limits);
  if (query.next()) {
    means.advance();
    return true;
  }
  if (query.error()) {
    generate_goal_deletion(intention, failure("internal_action", query.error()->message));
    return false;
  }
  generate_goal_deletion(
      intention,
      failure("constraint_failed",  // Jason's text
              "Constraint " + to_string(step.term) + " was not satisfied (" +
                  jason_position(*means.plan, step.pos) + ") un=" + jason_unifier_text(means)));
  return false;
}

bool ReasoningCycle::run_if(IntendedMeans& means, const Step& step) {
  means.advance();
  for (const Branch& branch : step.branches) {
    Query query(agent_, means.env, branch.condition, 0, agent_.settings().query_limits);
    if (query.next()) {
      if (branch.body && !branch.body->empty())
        means.cursors.push_back(Cursor{Cursor::Kind::branch, branch.body, 0, nullptr, {}, nullptr});
      return true;
    }
  }
  if (step.else_body && !step.else_body->empty())
    means.cursors.push_back(Cursor{Cursor::Kind::branch, step.else_body, 0, nullptr, {}, nullptr});
  return true;
}

bool ReasoningCycle::run_while(const IntentionPtr& intention, IntendedMeans& means,
                               const Step& step) {
  const bool reentry = !means.cursors.empty() && means.cursors.back().control == &step &&
                       means.cursors.back().index >= means.cursors.back().body->size();
  if (!reentry) {
    means.advance();
    means.cursors.push_back(Cursor{Cursor::Kind::while_loop, step.branches[0].body, 0, &step,
                                   means.env.mark(), nullptr});
  }
  Cursor& loop = means.cursors.back();
  means.env.undo(loop.mark);
  Query query(agent_, means.env, step.branches[0].condition, 0, agent_.settings().query_limits);
  if (query.next()) {
    if (++loop.iterations > agent_.settings().max_loop_iterations) {
      means.env.undo(loop.mark);
      generate_goal_deletion(intention,
                             loop_limit_failure(step, agent_.settings().max_loop_iterations));
      return false;
    }
    loop.index = 0;
    if (loop.body->empty()) {
      // An empty body would spin without ever yielding: end the loop.
      means.env.undo(loop.mark);
      means.cursors.pop_back();
    }
    return true;
  }
  means.env.undo(loop.mark);
  means.cursors.pop_back();
  return true;
}

bool ReasoningCycle::run_for(const IntentionPtr& intention, IntendedMeans& means,
                             const Step& step) {
  const bool reentry = !means.cursors.empty() && means.cursors.back().control == &step &&
                       means.cursors.back().index >= means.cursors.back().body->size();
  if (!reentry) {
    means.advance();
    Cursor loop{Cursor::Kind::for_loop, step.branches[0].body, 0, &step, means.env.mark(), nullptr};
    loop.for_query = std::make_unique<Query>(agent_, means.env, step.branches[0].condition, 0,
                                             agent_.settings().query_limits);
    means.cursors.push_back(std::move(loop));
  }
  Cursor& loop = means.cursors.back();
  if (loop.for_query && loop.for_query->next() && !loop.body->empty()) {
    if (++loop.iterations > agent_.settings().max_loop_iterations) {
      generate_goal_deletion(intention,
                             loop_limit_failure(step, agent_.settings().max_loop_iterations));
      return false;
    }
    loop.index = 0;
    return true;
  }
  means.env.undo(loop.mark);
  means.cursors.pop_back();
  return true;
}

}  // namespace teamd
