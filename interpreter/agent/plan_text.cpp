// Conversions between plans and their text.
#include "agent/plan_text.h"

#include <optional>

#include "syntax/parse.h"
#include "terms/plan_term.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string first_error(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Diagnostic::Severity::error) return d.message;
  return "cannot parse the plan";
}

// Built with append only: gcc 12 at -O3 reports a false -Wrestrict for
// `"literal" + std::string`, a known false positive that
// -Werror would turn into an error.
std::string prefixed(std::string_view prefix, const Term& term) {
  std::string out(prefix);
  out.append(to_string(term));
  return out;
}

void append_block(std::string& out, std::string_view opening, const Branch& branch) {
  out.append(opening).append(to_string(branch.condition)).append(") { ");
  out.append(body_to_string(*branch.body)).append(" }");
}

std::string step_to_string(const Step& step) {
  switch (step.kind) {
    case StepKind::action:
    case StepKind::internal_action:
    case StepKind::constraint:
      return to_string(step.term);
    case StepKind::achieve:
      return prefixed("!", step.term);
    case StepKind::achieve_new_focus:
      return prefixed("!!", step.term);
    case StepKind::test:
      return prefixed("?", step.term);
    case StepKind::add_belief:
      return prefixed("+", step.term);
    case StepKind::add_belief_new_focus:
      return prefixed("++", step.term);
    case StepKind::add_belief_front:
      return prefixed("+<", step.term);
    case StepKind::add_belief_end:
      return prefixed("+>", step.term);
    case StepKind::remove_belief:
      return prefixed("-", step.term);
    case StepKind::remove_belief_new_focus:
      return prefixed("--", step.term);
    case StepKind::replace_belief:
      return prefixed("-+", step.term);
    case StepKind::if_: {
      std::string out;
      for (std::size_t i = 0; i < step.branches.size(); ++i)
        append_block(out, i == 0 ? "if (" : " elif (", step.branches[i]);
      if (step.else_body)
        out.append(" else { ").append(body_to_string(*step.else_body)).append(" }");
      return out;
    }
    case StepKind::while_: {
      std::string out;
      append_block(out, "while (", step.branches[0]);
      return out;
    }
    case StepKind::for_: {
      std::string out;
      append_block(out, "for (", step.branches[0]);
      return out;
    }
    case StepKind::fork_and:
    case StepKind::fork_or: {
      std::string out;
      // As the grammar reads them: a branch of one simple formula bare, others as a
      // group `( a; b )` (a braced body is a term, not a branch).
      for (std::size_t i = 0; i < step.branches.size(); ++i) {
        if (i) out += step.kind == StepKind::fork_and ? " |&| " : " ||| ";
        const Body& branch = *step.branches[i].body;
        const bool bare = branch.size() == 1 && branch[0].branches.empty();
        if (bare) {
          out.append(body_to_string(branch));
        } else {
          out.append("(").append(body_to_string(branch)).append(")");
        }
      }
      return out;
    }
  }
  return "";
}

}  // namespace

namespace {

// Name__7 back to Name, Anon__7 to an unnamed variable (the names SourceForm(true) wrote).
AtomId plain_var_name(AtomId name) {
  const std::string_view text = atom_name(name);
  const std::size_t cut = text.rfind("__");
  if (cut == std::string_view::npos || cut + 2 >= text.size() ||
      text.find_first_not_of("0123456789", cut + 2) != std::string_view::npos)
    return name;
  if (text.substr(0, cut) == "Anon") return atoms::anonymous;
  return intern(text.substr(0, cut));
}

// The term with each variable named as `names` says (by index).
Term renamed_vars(const Term& t, const std::vector<AtomId>& names) {
  switch (t.kind()) {
    case TermKind::var:
      return t.var_index() < names.size() ? Term::var(t.var_index(), names[t.var_index()]) : t;
    case TermKind::structure: {
      if (t.is_ground()) return t;
      std::vector<Term> args;
      for (const Term& a : t.args()) args.push_back(renamed_vars(a, names));
      return Term::structure(t.functor(), std::move(args), renamed_vars(t.annots(), names),
                             t.negated());
    }
    case TermKind::cons:
      if (t.is_ground()) return t;
      return Term::cons(renamed_vars(t.head(), names), renamed_vars(t.tail(), names));
    case TermKind::expr: {
      if (t.is_ground()) return t;
      std::vector<Term> operands;
      for (const Term& o : t.operands()) operands.push_back(renamed_vars(o, names));
      return Term::expr(t.op(), std::move(operands), t.function());
    }
    default:
      return t;
  }
}

BodyPtr renamed_body(const Body& body, const std::vector<AtomId>& names) {
  auto out = std::make_shared<Body>(body);
  for (Step& step : *out) {
    step.term = renamed_vars(step.term, names);
    for (Branch& branch : step.branches) {
      branch.condition = renamed_vars(branch.condition, names);
      if (branch.body) branch.body = renamed_body(*branch.body, names);
    }
    if (step.else_body) step.else_body = renamed_body(*step.else_body, names);
  }
  return out;
}

std::optional<Trigger> trigger_of_term(const Term& t) {
  if (!is_trigger_term(t) || !t.arg(0).is_atom() || !(t.arg(1).is_literal() || t.arg(1).is_var()))
    return std::nullopt;
  const std::string_view kind = atom_name(t.arg(0).atom_id());
  if (kind.empty() || kind.size() > 2) return std::nullopt;
  Trigger out;
  switch (kind[0]) {
    case '+':
      out.op = TriggerOp::add;
      break;
    case '-':
      out.op = TriggerOp::remove;
      break;
    case '^':
      out.op = TriggerOp::goal_state;
      break;
    default:
      return std::nullopt;
  }
  out.type = kind.size() == 1 ? TriggerType::belief
             : kind[1] == '!' ? TriggerType::achieve
             : kind[1] == '?' ? TriggerType::test
                              : TriggerType::belief;
  if (kind.size() == 2 && kind[1] != '!' && kind[1] != '?') return std::nullopt;
  out.literal = t.arg(1);
  return out;
}

}  // namespace

Expected<PlanPtr> plan_from_term(const Term& term) {
  std::string text;
  bool numbered = false;
  if (term.is_string()) {
    text = std::string(term.string_value());
  } else if (is_plan_term(term) || is_trigger_term(term)) {
    const SourceForm source_form(true);
    numbered = true;
    if (is_plan_term(term)) {
      print_plan_parts(text, term);
    } else {
      print_plan_parts(text, Term::structure(plan_term_functor(),
                                             {Term::atom(nolabel_atom()), term,
                                              Term::atom(atoms::true_), empty_body_term()}));
    }
  } else {
    return Error{prefixed("not a plan: ", term)};
  }
  auto parsed = parse_plan(text);
  if (!parsed.ok()) return Error{first_error(parsed.diagnostics)};
  if (!numbered) return *parsed.value;
  auto plan = std::make_shared<Plan>(**parsed.value);
  for (AtomId& name : plan->var_names) name = plain_var_name(name);
  const std::vector<AtomId>& names = plan->var_names;
  plan->label = renamed_vars(plan->label, names);
  plan->trigger.literal = renamed_vars(plan->trigger.literal, names);
  plan->context = renamed_vars(plan->context, names);
  plan->body = renamed_body(*plan->body, names);
  return PlanPtr(std::move(plan));
}

Term label_from_term(const Term& term) {
  if (term.is_string()) {
    std::string_view text = term.string_value();
    if (!text.empty() && text.front() == '@') text.remove_prefix(1);
    if (auto parsed = parse_term(text); parsed.ok() && parsed.value->is_literal())
      return *parsed.value;
    if (auto plan = plan_from_term(term)) return (*plan)->label;
    return term;
  }
  if (is_plan_term(term)) return term.arg(0);
  return term;
}

Expected<Trigger> trigger_from_term(const Term& term) {
  if (is_trigger_term(term)) {
    if (auto trigger = trigger_of_term(term)) return *trigger;
    return Error{prefixed("not a trigger: ", term)};
  }
  if (is_plan_term(term)) {
    if (auto trigger = trigger_of_term(term.arg(1))) return *trigger;
    return Error{prefixed("not a trigger: ", term.arg(1))};
  }
  auto plan = plan_from_term(term);
  if (!plan) return plan.error();
  return (*plan)->trigger;
}

std::string body_to_string(const Body& body) {
  const SourceForm source_form;
  std::string out;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (i) out += "; ";
    out += step_to_string(body[i]);
  }
  return out;
}

std::string plan_to_string(const Plan& plan) {
  const SourceForm source_form;  // text that parse_plan reads back
  std::string out;
  if (!plan.label.is_nil()) out.append("@").append(to_string(plan.label)).append(" ");
  out.append(to_string(plan.trigger));
  if (!(plan.context.is_atom() && plan.context.atom_id() == atoms::true_))
    out.append(" : ").append(to_string(plan.context));
  if (!plan.goal_condition.is_nil()) out.append(" <: ").append(to_string(plan.goal_condition));
  if (plan.body && !plan.body->empty()) out.append(" <- ").append(body_to_string(*plan.body));
  out.append(".");
  return out;
}

std::string jason_source_url(const Plan& plan, AtomId file) {
  const std::string_view path = atom_name(file);
  const std::size_t slash = path.find_last_of('/');
  const std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  for (const Term* c = &plan.label.annots(); c->is_cons(); c = &c->tail()) {
    const Term& a = c->head();
    if (!a.is_structure() || a.arity() != 1 || atom_name(a.functor()) != "url" ||
        !a.arg(0).is_string())
      continue;
    const std::string_view url = a.arg(0).string_value();
    if (url.substr(url.find_last_of("/:") + 1) == base) return std::string(url);
  }
  return "file:" + std::string(path);
}

std::string jason_position(const Plan& plan, const SourcePos& pos) {
  if (pos.file == atoms::nil)
    return "nofile" + (pos.line ? ":" + std::to_string(pos.line) : std::string());
  return jason_source_url(plan, pos.file) + ":" + std::to_string(pos.line);
}

std::string jason_unifier_text(const IntendedMeans& means) {
  std::string out = "{";
  if (means.plan) {
    const Plan& plan = *means.plan;
    for (std::uint32_t slot = 0; slot < plan.var_count && slot < means.env.size(); ++slot) {
      if (!means.env.is_bound(slot) || slot >= plan.var_names.size() ||
          plan.var_names[slot] == atoms::anonymous)
        continue;
      if (out.size() > 1) out += ", ";
      out += std::string(atom_name(plan.var_names[slot])) + "=" +
             to_string(resolve(Term::var(slot, plan.var_names[slot]), 0, means.env));
    }
  }
  return out + "}";
}

std::string jason_means_text(const IntendedMeans& means) {
  std::string out = to_string(means.trigger) + " <- ";
  Body remaining;
  if (!means.cursors.empty() && means.cursors.front().body) {
    const Body& body = *means.cursors.front().body;
    const std::size_t from = std::min(means.cursors.front().index, body.size());
    remaining.assign(body.begin() + static_cast<std::ptrdiff_t>(from), body.end());
  }
  out += remaining.empty() ? std::string(".") : "... " + body_to_string(remaining);
  return out + " / " + jason_unifier_text(means);
}

}  // namespace teamd
