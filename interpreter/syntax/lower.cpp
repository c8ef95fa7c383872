// Lowering of terms, clauses, goals and plans (see lower.h).
#include "syntax/lower.h"

#include <algorithm>
#include <atomic>
#include <boost/container/small_vector.hpp>
#include <memory>

#include "logic/arith_functions.h"
#include "program/plan_as_term.h"
#include "syntax/grammar_entry.h"
#include "terms/annotated_var.h"
#include "terms/namespace.h"
#include "terms/plan_term.h"
#include "terms/term_order.h"
#include "terms/term_print.h"

namespace teamd::syntax {
namespace {

// Arguments, list items and annotations are collected on the stack before the term that
// holds them is built: most are short.
using TermBuffer = boost::container::small_vector<Term, 8>;

bool is_internal_action_text(std::string_view functor) {
  return !functor.empty() && functor[0] != '\'' && functor.find('.') != std::string_view::npos;
}

bool is_formula_op(Op op) { return is_relational(op) || is_logical(op); }

const char* describe(const ast::Node& node) {
  switch (node.kind) {
    case ast::NodeKind::number:
      return "a number";
    case ast::NodeKind::string:
      return "a string";
    case ast::NodeKind::list:
      return "a list";
    case ast::NodeKind::plan_term:
      return "a plan term";
    case ast::NodeKind::body_term:
      return "a plan body term";
    case ast::NodeKind::var:
      return "a variable";
    case ast::NodeKind::literal:
      return "a literal";
    case ast::NodeKind::unary:
    case ast::NodeKind::binary:
      return is_formula_op(node.op) ? "a formula" : "an arithmetic expression";
  }
  return "a term";
}

}  // namespace

// ---- Variables ----------------------------------------------------------------------

Term VarScope::variable(std::string_view name, std::uint32_t offset) {
  const auto index = static_cast<std::uint32_t>(names_.size());
  if (name[0] == '_') {  // `_` and `_Name`: a fresh variable at each occurrence (Jason)
    names_.push_back(name.size() == 1 ? atoms::anonymous : intern_name(name));
    return Term::var(index, names_.back());
  }
  for (Named& named : named_) {
    if (named.name == name) {
      ++named.occurrences;
      return Term::var(named.index, names_[named.index]);
    }
  }
  names_.push_back(intern_name(name));
  // The name as the atom table keeps it: a plan term's text, parsed again, does not last.
  named_.push_back(Named{atom_name(names_.back()), index, 1, offset});
  return Term::var(index, names_.back());
}

std::vector<std::pair<std::string, std::uint32_t>> VarScope::singletons() const {
  std::vector<std::pair<std::string, std::uint32_t>> out;
  for (const Named& named : named_)
    if (named.occurrences == 1) out.emplace_back(std::string(named.name), named.offset);
  return out;
}

void VarScope::count_uses_in(const VarScope& inner) {
  for (Named& named : named_)
    for (const Named& other : inner.named_)
      if (other.index == named.index && other.occurrences > named.occurrences) {
        named.occurrences = other.occurrences;
      }
}

// ---- Terms ------------------------------------------------------------------------------

Lowering::Lowering(const SourceText& source, std::vector<Diagnostic>& diagnostics)
    : source_(source),
      diagnostics_(diagnostics),
      file_(source.file().empty() ? atoms::nil : intern(source.file())) {}

SourcePos Lowering::pos(std::uint32_t offset) {
  last_line_ = source_.line_of(offset, last_line_);
  return SourcePos{file_, last_line_, source_.column_in_line(last_line_, offset)};
}

void Lowering::error(std::uint32_t offset, std::string message) {
  diagnostics_.push_back(source_.error(offset, std::move(message)));
}

void Lowering::warning(std::uint32_t offset, std::string message) {
  diagnostics_.push_back(source_.warning(offset, std::move(message)));
}

Term Lowering::term(const ast::Node& node, VarScope& scope) {
  switch (node.kind) {
    case ast::NodeKind::number:
      return Term::number(node.number);
    case ast::NodeKind::string:
      return Term::string(node.text);
    case ast::NodeKind::var:
      if (node.has_annots || node.negated) [[unlikely]]
        return annotated_var(node, scope);
      // A variable at the top of a formula in a module is in the module's namespace, as
      // if written `::X` (Jason's var(NS)): the literal it is bound to goes into it.
      if (node.has_ns || ns_context_ != atoms::default_ns) [[unlikely]]
        return namespaced(node, scope.variable(node.text, ast::offset_of(node)), scope);
      return scope.variable(node.text, ast::offset_of(node));
    case ast::NodeKind::literal:
      return literal(node, scope);
    case ast::NodeKind::list: {
      if (ns_context_ == atoms::default_ns) [[likely]]
        return list(node, scope);
      const AtomId outer = ns_context_;  // list items are terms: no namespace of the module
      ns_context_ = atoms::default_ns;
      Term out = list(node, scope);
      ns_context_ = outer;
      return out;
    }
    case ast::NodeKind::plan_term:
      return plan_term(node, scope, false);
    case ast::NodeKind::body_term:
      return plan_term(node, scope, true);
    case ast::NodeKind::unary:
    case ast::NodeKind::binary: {
      if (ns_ != atoms::default_ns && is_relational(node.op)) [[unlikely]]
        return relation(node, scope);
      Term operands[2];  // a unary node has one, a binary node two
      std::size_t count = 0;
      for (const ast::Node& operand : node.args) {
        Term t = term(operand, scope);
        // Jason keeps an atom operand of `=`, `==` ... a literal (.structure(Z) after Z = a).
        if (is_relational(node.op) && t.is_atom() && !t.is_nil() && t.atom_id() != atoms::true_ &&
            t.atom_id() != atoms::false_)
          t = Term::literal_atom(t.atom_id());
        operands[count++] = std::move(t);
      }
      return Term::expr_moving(node.op, std::span<Term>(operands, count));
    }
  }
  return Term();
}

Term Lowering::list(const ast::Node& node, VarScope& scope) {
  const std::size_t count = node.args.size() - (node.has_tail ? 1 : 0);
  TermBuffer items;
  auto item = node.args.begin();
  for (std::size_t i = 0; i < count; ++i, ++item) items.push_back(term(*item, scope));
  Term tail = node.has_tail ? term(node.args.back(), scope) : Term();
  return Term::list(std::span<const Term>(items.data(), items.size()), std::move(tail));
}

AtomId AtomCache::get(std::string_view text) {
  std::uint32_t hash = 2166136261u;  // FNV-1a
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
  Slot& slot = slots_[hash % slots_.size()];
  if (slot.valid && slot.text == text) return slot.id;
  slot.text = text;
  slot.id = intern(text);
  slot.valid = true;
  return slot.id;
}

// Annotations are a sorted set (as add_annot keeps them): sort once, keep the first of
// equal ones, and build the list once.
Term Lowering::lower_annots(const ast::Node& node, VarScope& scope) {
  const std::size_t count = node.annots.size() - (node.has_annot_tail ? 1 : 0);
  TermBuffer items;
  auto item = node.annots.begin();
  for (std::size_t i = 0; i < count; ++i, ++item) items.push_back(term(*item, scope));
  std::stable_sort(items.begin(), items.end(),
                   [](const Term& a, const Term& b) { return compare_terms(a, b) < 0; });
  items.erase(std::unique(items.begin(), items.end(),
                          [](const Term& a, const Term& b) { return compare_terms(a, b) == 0; }),
              items.end());
  Term tail = node.has_annot_tail ? term(node.annots.back(), scope) : Term();
  return Term::list(std::span<const Term>(items.data(), items.size()), std::move(tail));
}

Term Lowering::literal(const ast::Node& node, VarScope& scope) {
  // Arguments and annotations are terms: the module's namespace is not theirs (Jason).
  const AtomId context = ns_context_;
  ns_context_ = atoms::default_ns;
  TermBuffer args;
  for (const ast::Node& arg : node.args) args.push_back(term(arg, scope));
  Term annots;
  if (!node.annots.empty()) annots = lower_annots(node, scope);
  ns_context_ = context;
  AtomId functor = atoms_.get(node.text);
  if (!node.text.empty() && node.text[0] == 't' && args.empty() && !node.negated &&
      !node.has_annots && node.text == "this_ns") [[unlikely]]
    return Term::atom(ns_);  // the namespace of the module (Jason's thisnamespace)
  if ((node.has_ns || context != atoms::default_ns) && !is_internal_action_text(node.text))
      [[unlikely]] {
    Term plain = Term::structure_moving(functor, std::span<Term>(args.data(), args.size()),
                                        std::move(annots), node.negated);
    return namespaced(node, std::move(plain), scope);
  }
  if (context != atoms::default_ns && node.text == ".include" && args.size() == 1) [[unlikely]]
    args.push_back(Term::atom(context));  // .include("f") in a module: into its namespace
  // Only math.*, system.time and .length/.count are functions: test the first character
  // before the table.
  if (!node.negated && !node.has_annots && !node.text.empty() &&
      (node.text[0] == 'm' || node.text[0] == '.' || node.text[0] == 's') &&
      is_arithmetic_function(node.text, args.size()))
    return Term::expr_moving(Op::call, std::span<Term>(args.data(), args.size()), functor);
  if (!functions_.empty() && !node.negated && !node.has_annots) [[unlikely]] {
    for (const auto& [name, arity] : functions_)
      if (name == functor && arity == args.size())
        return Term::expr_moving(Op::call, std::span<Term>(args.data(), args.size()), functor);
  }
  if (is_internal_action_text(node.text)) {
    if (node.has_annots) error(ast::offset_of(node), "internal actions cannot have annotations");
    if (node.negated) error(ast::offset_of(node), "internal actions cannot be negated");
  }
  return Term::structure_moving(functor, std::span<Term>(args.data(), args.size()),
                                std::move(annots), node.negated);
}

// ---- Namespaces -------------------------------------------------------------------------

unsigned next_namespace_id() {
  static std::atomic<unsigned> counter{0};  // process-wide, as Jason's (NameSpace.nsCounter)
  return ++counter;
}

AtomId Lowering::declare_local(AtomId ns) {
  for (const auto& [name, local] : local_)
    if (name == ns) return local;
  const AtomId local =
      intern("#" + std::to_string(next_namespace_id()) + std::string(atom_name(ns)));
  local_.emplace_back(ns, local);
  return local;
}

void Lowering::declare_global(AtomId ns) {
  std::erase_if(local_, [&](const auto& entry) { return entry.first == ns; });
}

AtomId Lowering::map_local(AtomId ns) const {
  for (const auto& [name, local] : local_)
    if (name == ns) return local;
  return ns;
}

// The namespace a literal's `ns::`, `::` or none gives it (an atom; not for NS::).
AtomId Lowering::written_namespace(const ast::Node& node) {
  if (!node.has_ns) return map_local(ns_context_);
  if (node.ns.empty() || node.ns == "this_ns") return map_local(ns_);
  if (node.ns == "default") return atoms::default_ns;
  return map_local(atoms_.get(node.ns));
}

// `plain` (the literal or variable as written, unqualified) in its namespace: the
// qualified literal, or "::"(NS, L) while a part is a variable. Jason's keywords (source,
// self, tell, ...) stay in the default namespace.
Term Lowering::namespaced(const ast::Node& node, Term plain, VarScope& scope) {
  if (node.ns_var) {
    Term ns = scope.variable(node.ns, ast::offset_of(node));
    return Term::structure(atoms::ns_functor, {std::move(ns), std::move(plain)});
  }
  const AtomId ns = written_namespace(node);
  if (plain.is_var()) {
    if (ns == atoms::default_ns && node.ns == "default") return plain;
    return Term::structure(atoms::ns_functor, {Term::atom(ns), std::move(plain)});
  }
  static const std::pair<std::string_view, std::size_t> keywords[] = {
      {"atomic", 0}, {"breakpoint", 0}, {"all_unifs", 0}, {"default", 0},
      {"source", 1}, {"self", 0},       {"percept", 0},   {"tell", 0},
      {"untell", 0}, {"achieve", 0},    {"unachieve", 0}, {"askOne", 0},
      {"askAll", 0}, {"askHow", 0},     {"tellHow", 0},   {"untellHow", 0}};
  for (const auto& [name, arity] : keywords)
    if (node.text == name && plain.arity() == arity) return plain;
  return in_namespace(Term::atom(ns), plain);
}

// A relation's operands are terms, not literals: the module's namespace is not theirs,
// and one written in it loses it (Jason's parser strips it).
Term Lowering::relation(const ast::Node& node, VarScope& scope) {
  const AtomId context = ns_context_;
  ns_context_ = atoms::default_ns;
  Term operands[2];
  std::size_t count = 0;
  for (const ast::Node& operand : node.args) {
    Term t = term(operand, scope);
    if (t.is_literal() && namespace_of(t.functor()) == map_local(ns_))
      t = in_namespace(Term::atom(atoms::default_ns), t);
    operands[count++] = std::move(t);
  }
  ns_context_ = context;
  return Term::expr_moving(node.op, std::span<Term>(operands, count));
}

// X[a], ~X: "$avar"(X)[a], negated for ~X (see is_annotated_var in term.h).
Term Lowering::annotated_var(const ast::Node& node, VarScope& scope) {
  Term var = scope.variable(node.text, ast::offset_of(node));
  Term annots = node.has_annots ? lower_annots(node, scope) : Term();
  return Term::structure(avar_functor, std::span<const Term>(&var, 1), std::move(annots),
                         node.negated);
}

Term Lowering::required_literal(const ast::Node& node, VarScope& scope, const char* what) {
  Term t = term(node, scope);
  if (node.kind == ast::NodeKind::var) return t;
  if (node.kind != ast::NodeKind::literal || t.is_expr()) {
    error(ast::offset_of(node),
          std::string("expected a literal for ") + what + ", found " + describe(node));
  } else if (is_internal_action_text(node.text)) {
    error(ast::offset_of(node), std::string("an internal action cannot be ") + what);
  }
  return t;
}

// ---- Clauses, goals, plans -----------------------------------------------------------------

Clause Lowering::clause(const ast::Clause& clause) {
  VarScope scope(&atoms_);
  Clause out;
  out.pos = pos(ast::offset_of(clause));
  if (clause.head.kind == ast::NodeKind::var)
    error(ast::offset_of(clause.head), "a variable cannot be a belief");
  out.head = required_literal(clause.head, scope, "a belief");
  out.body = clause.body ? term(*clause.body, scope) : Term::atom(atoms::true_);
  out.var_count = scope.count();
  if (clause.body) warn_singletons(scope, "the rule for '" + to_string(out.head) + "'");
  return out;
}

InitialGoal Lowering::goal(const ast::Goal& goal) {
  VarScope scope(&atoms_);
  InitialGoal out;
  out.pos = pos(ast::offset_of(goal));
  if (goal.literal.kind == ast::NodeKind::var)
    error(ast::offset_of(goal.literal), "a variable cannot be an initial goal");
  out.literal = required_literal(goal.literal, scope, "an initial goal");
  out.var_count = scope.count();
  return out;
}

void Lowering::plan_parts(Plan& out, const ast::Plan& plan, VarScope& scope) {
  if (plan.label) {
    Term label = term(*plan.label, scope);
    for (const Term& annot : list_items(label.annots()))
      if (annot.is_atom() && annot.atom_id() == atoms::atomic) out.atomic = true;
    // `@[atomic, test]` has annotations but no name: the name is generated on load, the
    // annotations stay (Jason's tester finds its test plans by them).
    if (!plan.label->text.empty() || label.has_annots()) out.label = std::move(label);
  }
  const ast::Trigger& trigger = plan.trigger;
  out.trigger.op = trigger.op == '-'   ? TriggerOp::remove
                   : trigger.op == '^' ? TriggerOp::goal_state
                                       : TriggerOp::add;
  out.trigger.type = trigger.type == '!'   ? TriggerType::achieve
                     : trigger.type == '?' ? TriggerType::test
                                           : TriggerType::belief;
  out.trigger.literal = required_literal(trigger.literal, scope, "a triggering event");
  out.context = plan.context ? term(*plan.context, scope) : Term::atom(atoms::true_);
  if (plan.goal_condition) out.goal_condition = term(*plan.goal_condition, scope);
  out.body = body(plan.body, scope);
}

Term Lowering::plan_term(const ast::Node& node, VarScope& scope, bool body_only) {
  // Parsed again from the text between the braces, padded so that offsets (and so lines
  // of diagnostics) are those of the whole source.
  const std::string_view whole = source_.text();
  std::size_t at = 0;
  if (!node.text.empty() && node.text.data() >= whole.data() &&
      node.text.data() <= whole.data() + whole.size())
    at = static_cast<std::size_t>(node.text.data() - whole.data());
  static constexpr std::string_view body_prefix = "+!b <- ";
  std::string text;
  if (body_only) {
    if (node.text.empty()) return empty_body_term(PlanForm::term);  // { }
    const std::size_t pad = at >= body_prefix.size() ? at - body_prefix.size() : 0;
    text.assign(pad, ' ');
    text.append(body_prefix);
  } else {
    text.assign(at, ' ');
  }
  text.append(node.text);
  Arena arena;
  ast::Plan parsed;
  SyntaxError syntax_error;
  if (!parse_plan_syntax(text, arena, parsed, syntax_error, 2000)) {
    error(static_cast<std::uint32_t>(std::min<std::size_t>(syntax_error.offset, whole.size())),
          syntax_error.message);
    return Term();
  }
  Plan plan;
  plan_parts(plan, parsed, scope);
  if (body_only)
    return plan.body ? body_to_term(*plan.body, PlanForm::term) : empty_body_term(PlanForm::term);
  // {+!g}: a trigger (Jason's Trigger as a term).
  if (!parsed.label && !parsed.context && parsed.body.empty())
    return trigger_to_term(plan.trigger, PlanForm::term);
  return plan_to_term(plan);
}

PlanPtr Lowering::plan(const ast::Plan& plan, bool warn) {
  VarScope scope(&atoms_);
  return plan_in(plan, warn, scope);
}

PlanPtr Lowering::plan_in(const ast::Plan& plan, bool warn, VarScope& scope) {
  auto out = std::make_shared<Plan>();
  out->pos = pos(ast::offset_of(plan));
  out->code_line = plan.label || plan.code_at == 0 ? out->pos.line : pos(plan.code_at).line;
  if (plan.label && plan.label->kind == ast::NodeKind::var)
    error(ast::offset_of(*plan.label),
          "a variable plan label is only allowed in a plan term ({@L +!g <- ...})");
  plan_parts(*out, plan, scope);
  out->var_count = scope.count();
  out->var_names = scope.names();
  for (const ast::Plan& inner : plan.subplans) {
    // Each sub-plan sees this plan's variables; a variable this plan names once and a
    // sub-plan uses again is no singleton. The sub-plan warns of its own singletons.
    VarScope inner_scope = scope;
    out->subplans.push_back(plan_in(inner, warn, inner_scope));
    scope.count_uses_in(inner_scope);
  }
  if (warn) warn_singletons(scope, "the plan for '" + to_string(out->trigger) + "'");
  return out;
}

void Lowering::warn_singletons(const VarScope& scope, const std::string& where) {
  for (const auto& [name, offset] : scope.singletons())
    warning(offset, "singleton variable '" + name + "' in " + where + " (use _" + name +
                        " or _ if this is intended)");
}

// ---- Bodies -------------------------------------------------------------------------------

BodyPtr Lowering::body(const ast::Body& steps, VarScope& scope) {
  auto out = std::make_shared<Body>();
  out->reserve(steps.size());
  for (const ast::Step& step : steps) append_step(*out, step, scope);
  return out;
}

void Lowering::append_step(Body& out, const ast::Step& step, VarScope& scope) {
  if (step.group) {  // ( a; b ) outside a fork: just its steps, in order
    for (const ast::Step& inner : step.branches.front().body) append_step(out, inner, scope);
    return;
  }
  switch (step.kind) {
    case StepKind::if_:
    case StepKind::while_:
    case StepKind::for_:
    case StepKind::fork_and:
    case StepKind::fork_or: {
      Step s;
      s.kind = step.kind;
      s.pos = pos(ast::offset_of(step));
      const bool forks = step.kind == StepKind::fork_and || step.kind == StepKind::fork_or;
      s.branches.reserve(step.branches.size());
      for (const ast::Branch& branch : step.branches) {
        Term condition = forks ? Term() : term(branch.condition, scope);
        s.branches.push_back(Branch{std::move(condition), body(branch.body, scope)});
      }
      if (step.has_else) s.else_body = body(step.else_body, scope);
      out.push_back(std::move(s));
      return;
    }
    default:
      append_formula(out, step, scope);
  }
}

// Jason's parser turns if/while/for and the fork operators into these internal actions; in
// teamd they are body steps, and the hand-written action (whose {..} arguments would need
// the plan's variables) is refused at load time rather than failing when it runs.
void Lowering::reject_control_action(const ast::Node& node) {
  static const std::pair<std::string_view, std::string_view> control[] = {
      {".if_then_else", "if (C) { ... } elif (C) { ... } else { ... }"},
      {".loop", "while (C) { ... }"},
      {".foreach", "for (C) { ... }"},
      {".fork", "B1 |&| B2 or B1 ||| B2"},
      {".join", "B1 |&| B2 or B1 ||| B2"}};
  for (const auto& [name, construct] : control)
    if (node.text == name)
      error(ast::offset_of(node), "'" + std::string(name) + "' is what Jason makes of " +
                                      std::string(construct) + ": write that instead");
}

// Simple steps: classifies a plain formula (action, internal action or constraint) and
// checks that goals and belief updates have a literal.
void Lowering::append_formula(Body& out, const ast::Step& step, VarScope& scope) {
  const ast::Node& node = step.term;
  const std::uint32_t at = ast::offset_of(node);
  Step s;
  s.kind = step.kind;
  s.pos = pos(ast::offset_of(step));
  switch (step.kind) {
    case StepKind::action:
      if (node.kind == ast::NodeKind::literal) {
        s.term = term(node, scope);
        if (s.term.is_expr()) {
          // An arithmetic function as a formula (`math.median(L);`): Jason accepts it; it
          // runs as an action (ReasoningCycle::run_action says what it does).
          if (s.term.op() != Op::call)
            error(at, "'" + std::string(node.text) +
                          "' is an arithmetic expression, not a body formula");
        } else if (s.term.is_atom() && s.term.atom_id() == atoms::true_) {
          return;  // `<- true` and `; true;` do nothing
        } else if (is_internal_action_text(node.text)) {
          s.kind = StepKind::internal_action;
          reject_control_action(node);
        } else if (node.negated) {
          error(at, "an action cannot be strongly negated");
        }
      } else if (node.kind == ast::NodeKind::var) {
        s.term = term(node, scope);
      } else if ((node.kind == ast::NodeKind::binary || node.kind == ast::NodeKind::unary) &&
                 is_formula_op(node.op)) {
        s.kind = StepKind::constraint;
        s.term = term(node, scope);
      } else {
        error(at, std::string("expected a body formula, found ") + describe(node));
      }
      break;
    case StepKind::test:
      s.term = term(node, scope);
      break;
    case StepKind::achieve:
    case StepKind::achieve_new_focus:
      s.term = required_literal(node, scope, "a goal");
      break;
    default:  // belief updates; `+{ plan }` and `-{ plan }` add and remove plans, as in Jason
      if (node.kind == ast::NodeKind::plan_term &&
          (s.kind == StepKind::add_belief || s.kind == StepKind::add_belief_end ||
           s.kind == StepKind::remove_belief)) {
        static const AtomId add_plan = intern(".add_plan");
        static const AtomId remove_plan = intern(".remove_plan");
        Term plan = term(node, scope);
        if (s.kind == StepKind::remove_belief) {
          s.term = Term::structure(remove_plan, {std::move(plan)});
        } else {
          Term where = Term::atom(s.kind == StepKind::add_belief ? "begin" : "end");
          s.term = Term::structure(add_plan, {std::move(plan), Term::atom(atoms::self), where});
        }
        s.kind = StepKind::internal_action;
        break;
      }
      s.term = required_literal(node, scope, "a belief update");
  }
  out.push_back(std::move(s));
}

}  // namespace teamd::syntax
