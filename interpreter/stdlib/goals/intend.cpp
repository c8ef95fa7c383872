// .intend(G), .desire(G), .intention(Id, State[, Stack[, current]]), .current_intention(I): what
// the agent is committed to, as backtracking internal actions.
#include <algorithm>
#include <cmath>

#include "agent/action_context.h"
#include "agent/plan_text.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "stdlib/goals/goals.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

// Yields each candidate in turn unified with argument `arg`.
class Candidates final : public SolutionSource {
 public:
  Candidates(IaCall& call, std::size_t arg, std::vector<Term> items)
      : pattern_(call.raw_arg(arg)), offset_(call.offset()), items_(std::move(items)) {}
  Candidates(Term pattern, std::uint32_t offset, std::vector<Term> items)
      : pattern_(std::move(pattern)), offset_(offset), items_(std::move(items)) {}
  bool next(Bindings& env) override {
    while (index_ < items_.size()) {
      const Term& item = items_[index_++];
      const std::uint32_t span = var_span(item);
      const std::uint32_t offset = span ? env.allocate(span) : 0;
      if (unify(pattern_, offset_, item, offset, env)) return true;
    }
    return false;
  }

 private:
  Term pattern_;
  std::uint32_t offset_;
  std::vector<Term> items_;
  std::size_t index_ = 0;
};

std::vector<Term> intended_goals(ActionContext& agent, bool include_suspended) {
  std::vector<Term> goals;
  for (const auto& [id, intention] : agent.intentions()) {
    if (!include_suspended && intention->suspended_by_user) continue;
    for (auto it = intention->stack.rbegin(); it != intention->stack.rend(); ++it) {
      const Trigger& t = (*it)->trigger;
      if (t.op == TriggerOp::add && t.type == TriggerType::achieve) goals.push_back(t.literal);
    }
  }
  return goals;
}

IaResult intend(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".intend needs a goal", "wrong_arguments");
  if (call.arity() == 1)
    return IaResult::solutions(
        std::make_unique<Candidates>(call, 0, intended_goals(call.agent(), false)));
  // .intend(G, Id): also the id of the intention that has G.
  std::vector<Term> pairs;
  for (const auto& [id, intention] : call.agent().intentions()) {
    if (intention->suspended_by_user) continue;
    for (auto it = intention->stack.rbegin(); it != intention->stack.rend(); ++it) {
      const Trigger& t = (*it)->trigger;
      if (t.op == TriggerOp::add && t.type == TriggerType::achieve)
        pairs.push_back(
            Term::structure(intern("i"), {t.literal, Term::number(static_cast<double>(id))}));
    }
  }
  const Term pattern = Term::structure(intern("i"), {call.raw_arg(0), call.raw_arg(1)});
  return IaResult::solutions(
      std::make_unique<Candidates>(pattern, call.offset(), std::move(pairs)));
}

IaResult desire(IaCall& call) {
  if (call.arity() < 1) return IaResult::error(".desire needs a goal", "wrong_arguments");
  std::vector<Term> goals;
  for (const Event& e : call.agent().events())
    if (e.trigger.op == TriggerOp::add && e.trigger.type == TriggerType::achieve)
      goals.push_back(e.trigger.literal);
  for (const Event& e : call.agent().suspended_events())  // Jason's pending events
    if (e.trigger.op == TriggerOp::add && e.trigger.type == TriggerType::achieve)
      goals.push_back(e.trigger.literal);
  for (Term& g : intended_goals(call.agent(), true)) goals.push_back(std::move(g));
  return IaResult::solutions(std::make_unique<Candidates>(call, 0, std::move(goals)));
}

// Java's String.hashCode of a variable's name (over UTF-16 code units, as Jason's VarTerm
// hashes), to list a unifier in the order of Jason's HashMap.
std::uint32_t intend_java_hash(std::string_view name) {
  std::uint32_t h = 0;
  for (std::size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    std::uint32_t cp = c;
    std::size_t n = 1;
    if (c >= 0xF0) {
      cp = c & 0x07u;
      n = 4;
    } else if (c >= 0xE0) {
      cp = c & 0x0Fu;
      n = 3;
    } else if (c >= 0xC0) {
      cp = c & 0x1Fu;
      n = 2;
    }
    for (std::size_t k = 1; k < n && i + k < name.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(name[i + k]) & 0x3Fu);
    i += n;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      h = 31 * h + (0xD800u + (cp >> 10));
      h = 31 * h + (0xDC00u + (cp & 0x3FFu));
    } else {
      h = 31 * h + cp;
    }
  }
  return h;
}

// The free variables of a standalone term numbered from `base` up (to join terms made apart).
Term intend_shift_vars(const Term& t, std::uint32_t base) {
  if (base == 0 || t.is_ground()) return t;
  switch (t.kind()) {
    case TermKind::var:
      return Term::var(t.var_index() + base, t.var_name());
    case TermKind::structure: {
      std::vector<Term> args;
      args.reserve(t.arity());
      for (const Term& a : t.args()) args.push_back(intend_shift_vars(a, base));
      return Term::structure(t.functor(), std::move(args), intend_shift_vars(t.annots(), base),
                             t.negated());
    }
    case TermKind::cons: {
      std::vector<Term> heads;
      const Term* c = &t;
      for (; c->is_cons(); c = &c->tail()) heads.push_back(intend_shift_vars(c->head(), base));
      return Term::list(heads, intend_shift_vars(*c, base));
    }
    case TermKind::expr: {
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(intend_shift_vars(o, base));
      return Term::expr(t.op(), std::move(operands), t.function());
    }
    default:
      return t;
  }
}

// The bindings an intended means shows: its own, and, for a +!g whose failure a -!g plan
// above it handles, what that plan's trigger has bound (Jason's failure event shares the
// goal's variables: `-!g(failure)` shows g(failure) in the +!g intended means too).
Bindings intend_view(const Intention& intention, std::size_t depth) {
  const IntendedMeans& im = *intention.stack[depth];
  Bindings view = im.env;
  if (!im.plan) return view;
  for (std::size_t d = depth + 1; d < intention.stack.size(); ++d) {
    const IntendedMeans& handler = *intention.stack[d];
    if (!handler.handles_failure_at || *handler.handles_failure_at != depth || !handler.plan)
      continue;
    const Term shown = resolve(handler.trigger.literal, handler.plan->var_count, handler.env);
    const std::uint32_t span = var_span(shown);
    const std::uint32_t offset = span ? view.allocate(span) : 0;
    unify_no_annots(im.trigger.literal, im.plan->var_count, shown, offset, view);
    break;
  }
  return view;
}

// Jason's IntendedMeans.getAsTerm: im(Label, {Trigger}, {RemainingBody}, Unifier), the label
// with the plan's code_src and code_line; the trigger in the current bindings; the body as
// written, its variables renamed apart (Jason does not apply the unifier to it); the unifier
// as [map(_, Value), ...]: each bound variable of the plan (named ones in the order of
// Jason's HashMap, then the unnamed), then each variable of the event bound to a value no
// variable of the plan holds, each key a fresh variable.
// The free variables are numbered from `base`, which is moved past them, so that the entries of
// one stack keep their variables apart.
Term describe_intended_means(const Intention& intention, std::size_t depth, std::uint32_t& base) {
  static const AtomId im_functor = intern("im"), map_functor = intern("map");
  const IntendedMeans& im = *intention.stack[depth];
  if (!im.plan) {
    const Term trigger = intend_shift_vars(trigger_to_term(im.trigger, PlanForm::term), base);
    base += var_span(trigger);
    return Term::structure(im_functor,
                           {Term(), trigger, body_to_term({}, PlanForm::term), Term::list({})});
  }
  const Plan& plan = *im.plan;
  Term annots = plan.label.annots();
  annots = add_annot(annots,
                     Term::structure(intern("code_src"),
                                     {Term::string(plan.pos.file == atoms::nil
                                                       ? std::string("no_code")
                                                       : jason_source_url(plan, plan.pos.file))}));
  annots = add_annot(
      annots,
      Term::structure(
          intern("code_line"),
          {Term::number(static_cast<double>(plan.code_line ? plan.code_line : plan.pos.line))}));
  const Term label = with_annots(plan.label, annots);
  // What is left to run, as Jason's body holds it: the rest of the innermost block (an
  // if's branch, a loop's body) first, then the rest of each enclosing block.
  Body remaining;
  for (auto c = im.cursors.rbegin(); c != im.cursors.rend(); ++c) {
    if (!c->body) continue;
    const std::size_t from = std::min(c->index, c->body->size());
    remaining.insert(remaining.end(), c->body->begin() + static_cast<std::ptrdiff_t>(from),
                     c->body->end());
  }
  const Bindings view = intend_view(intention, depth);
  const std::uint32_t vars = plan.var_count;
  const std::uint32_t event_end = std::min(
      view.size(), im.trigger.literal.is_ground() ? vars : vars + var_span(im.trigger.literal));
  // The body's variables and the keys in slots past the view: free, distinct from all.
  const std::uint32_t body_base = view.size();
  std::uint32_t next_key = body_base + vars;
  struct Entry {
    bool unnamed;
    std::uint32_t bucket;
    Term pair;
  };
  std::vector<Entry> entries;
  std::vector<bool> held(event_end > vars ? event_end - vars : 0, false);
  for (std::uint32_t slot = 0; slot < vars && slot < view.size(); ++slot) {
    if (!view.is_bound(slot)) continue;
    const Bindings::Deref one = view.bound_value(slot);
    if (one.term->is_var()) {
      const std::uint32_t to = one.offset + one.term->var_index();
      if (to >= vars && to < event_end) held[to - vars] = true;
    }
    const AtomId name = slot < plan.var_names.size() ? plan.var_names[slot] : atoms::anonymous;
    const std::string_view text = atom_name(name);
    entries.push_back({text.empty() || text[0] == '_', intend_java_hash(text),
                       Term::structure(map_functor, {Term::var(next_key++, atoms::anonymous),
                                                     Term::var(slot, name)})});
  }
  // Java's HashMap: buckets of (h ^ h >>> 16) & (capacity - 1), capacity 16 doubled past 3/4.
  std::uint32_t capacity = 16;
  std::size_t total = entries.size();
  for (std::uint32_t e = vars; e < event_end; ++e)
    if (view.is_bound(e) && !held[e - vars] &&
        !view.deref(Term::var(e, atoms::anonymous), 0).term->is_var())
      ++total;
  while (total > capacity / 4 * 3) capacity *= 2;
  for (Entry& e : entries) e.bucket = (e.bucket ^ (e.bucket >> 16)) & (capacity - 1);
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.unnamed != b.unnamed ? b.unnamed : (!a.unnamed && a.bucket < b.bucket);
  });
  std::vector<Term> pairs;
  for (Entry& e : entries) pairs.push_back(std::move(e.pair));
  for (std::uint32_t e = vars; e < event_end; ++e) {
    if (!view.is_bound(e) || held[e - vars]) continue;
    if (view.deref(Term::var(e, atoms::anonymous), 0).term->is_var()) continue;
    pairs.push_back(Term::structure(
        map_functor, {Term::var(next_key++, atoms::anonymous), Term::var(e, atoms::anonymous)}));
  }
  const Term whole = Term::structure(
      im_functor,
      {label,
       trigger_to_term(
           Trigger{im.trigger.op, im.trigger.type, intend_shift_vars(im.trigger.literal, vars)},
           PlanForm::term),
       intend_shift_vars(body_to_term(remaining, PlanForm::term), body_base), Term::list(pairs)});
  std::uint32_t free = 0;
  const Term described =
      intend_shift_vars(with_unnamed_vars(resolve_keep_exprs(whole, 0, view, &free)), base);
  base += free;
  return described;
}

Term describe_intention(const Intention& intention) {
  std::vector<Term> stack;
  std::uint32_t base = 0;
  for (std::size_t d = intention.stack.size(); d-- > 0;)
    stack.push_back(describe_intended_means(intention, d, base));
  return Term::structure(intern("intention"),
                         {Term::number(static_cast<double>(intention.id)), Term::list(stack)});
}

IaResult current_intention(IaCall& call) {
  call.agent().print(
      ".current_intention( intention(I,S) ) was replaced by .intention(I,_,S,current)");
  Intention* current = call.agent().current_intention();
  if (!current || call.arity() < 1) return IaResult::fail();
  return call.unify_arg(0, describe_intention(*current)) ? IaResult::success() : IaResult::fail();
}

// Jason's Intention.getStateBasedOnPlace, with the reason of a wait as an annotation:
// running, waiting[reason(wait(Id)[time(100)])], waiting[reason(.send(...))],
// waiting[action(go(1))], suspended.
Term intention_state(const Intention& intention) {
  static const AtomId running = intern("running"), waiting = intern("waiting"),
                      suspended = intern("suspended"), reason = intern("reason"),
                      action = intern("action");
  if (intention.suspended_by_user || intention.state == IntentionState::suspended)
    return Term::atom(suspended);
  switch (intention.state) {
    case IntentionState::waiting_timer:
    case IntentionState::waiting_condition:
    case IntentionState::waiting_message:
    case IntentionState::waiting_action:
    case IntentionState::waiting_join: {
      const Term why = wait_reason(intention);
      if (why.is_nil()) return Term::atom(waiting);
      const AtomId key = intention.state == IntentionState::waiting_action ? action : reason;
      return with_annots(Term::atom(waiting), Term::list({Term::structure(key, {why})}));
    }
    case IntentionState::waiting_goal_condition:
      return with_annots(
          Term::atom(waiting),
          Term::list({Term::structure(reason, {Term::atom("wait_goal_condition")})}));
    default:
      return Term::atom(running);
  }
}

// .intention(Id, State[, Stack[, current]]): backtracks over the intentions (Id, State and
// Stack, the im(...) list of .current_intention); with `current`, only the caller's.
IaResult intention(IaCall& call) {
  if (call.arity() < 2 || call.arity() > 4)
    return IaResult::error("Wrong number of arguments for internal action 'intention'",
                           "wrong_arguments");
  std::vector<const Intention*> chosen;
  if (call.arity() == 4 && to_string(call.arg(3)) == "current") {
    if (!call.intention()) {
      call.agent().print(
          ".intention wants the current intention, but I cannot identify which is the current "
          "intention!");
      return IaResult::fail();
    }
    chosen.push_back(call.intention());
  } else {
    // Jason's Circumstance.getAllIntentions gives the selected (the caller's) intention first.
    if (call.intention()) chosen.push_back(call.intention());
    for (const auto& [id, i] : call.agent().intentions())
      if (i.get() != call.intention()) chosen.push_back(i.get());
  }
  struct Answer {
    Term id, state, stack;
  };
  const bool current = call.arity() == 4;
  std::vector<Answer> answers;
  for (const Intention* i : chosen) {
    Answer a{Term::number(static_cast<double>(i->id)),
             current ? Term::atom(intern("running")) : intention_state(*i), Term()};
    if (call.arity() >= 3) a.stack = describe_intention(*i).arg(1);
    answers.push_back(std::move(a));
  }
  const Term pattern =
      call.arity() >= 3
          ? Term::structure(intern("i"), {call.raw_arg(0), call.raw_arg(1), call.raw_arg(2)})
          : Term::structure(intern("i"), {call.raw_arg(0), call.raw_arg(1)});
  std::vector<Term> items;
  for (Answer& a : answers)
    items.push_back(call.arity() >= 3 ? Term::structure(intern("i"), {a.id, a.state, a.stack})
                                      : Term::structure(intern("i"), {a.id, a.state}));
  return IaResult::solutions(
      std::make_unique<Candidates>(pattern, call.offset(), std::move(items)));
}

}  // namespace

void register_intend(IaRegistry& registry) {
  registry.add(".intend", intend);
  registry.add(".desire", desire);
  registry.add(".current_intention", current_intention);
  registry.add(".intention", intention);
}

}  // namespace teamd
