// Jason-compatible term printing, including Java's Double.toString for numbers.
#include "terms/term_print.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "terms/annotated_var.h"
#include "terms/collection.h"
#include "terms/plan_term.h"
#include "terms/rule_term.h"

namespace teamd {
namespace {

thread_local bool source_form = false;
thread_local bool numbered_vars = false;

// Deepest nesting of structures, lists and expressions printed; deeper parts print as "...".
constexpr std::size_t max_print_depth =
    2'000;  // the parser's nesting limit: deeper cannot be read back

void print_string(std::string& out, std::string_view text) {
  out += '"';
  if (!source_form) {
    out += text;
  } else {
    for (const char c : text) {
      switch (c) {
        case '"':
          out += "\\\"";
          break;
        case '\\':
          out += "\\\\";
          break;
        case '\n':
          out += "\\n";
          break;
        case '\t':
          out += "\\t";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\b':
          out += "\\b";
          break;
        case '\f':
          out += "\\f";
          break;
        default:
          out += c;
      }
    }
  }
  out += '"';
}

// Java's Double.toString from the shortest round-trip digits: plain notation for
// 1e-3 <= |d| < 1e7, otherwise computerized scientific notation (1.0E-4, 1.2E7).
std::string java_double(double d) {
  if (std::isnan(d)) return "NaN";
  if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
  if (d == 0) return std::signbit(d) ? "-0.0" : "0.0";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  std::string out;
  if (sci[0] == '-') {
    out = "-";
    sci.erase(0, 1);
  }
  const auto e_pos = sci.find('e');
  std::string digits;
  for (std::size_t i = 0; i < e_pos; ++i)
    if (sci[i] != '.') digits += sci[i];
  const int exponent = std::atoi(sci.c_str() + e_pos + 1);
  const double magnitude = std::fabs(d);
  if (magnitude >= 1e-3 && magnitude < 1e7) {
    if (exponent >= 0) {
      std::string int_part = digits.substr(0, std::min<std::size_t>(digits.size(), exponent + 1));
      while (static_cast<int>(int_part.size()) < exponent + 1) int_part += '0';
      std::string frac = digits.size() > static_cast<std::size_t>(exponent + 1)
                             ? digits.substr(exponent + 1)
                             : "0";
      out += int_part + "." + frac;
    } else {
      out += "0." + std::string(-exponent - 1, '0') + digits;
    }
  } else {
    out += digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0") + "E" +
           std::to_string(exponent);
  }
  return out;
}

void print_list(std::string& out, const Term& list);

void print_annots(std::string& out, const Term& annots) {
  if (annots.is_nil()) return;
  print_list(out, annots);
}

// As Jason prints them: a set {a,b}, a map {k->v,k2->v2}, a queue [a, b] (Java's
// collection text, ", " between the elements).
void print_collection(std::string& out, const Term& t) {
  const Collection& c = collection_of(t);
  if (c.kind() == CollectionKind::map) {
    out += '{';
    const char* sep = "";
    for (const auto& [k, v] : c.entries()) {
      out += sep;
      print_term(out, k);
      out += "->";
      print_term(out, v);
      sep = ",";
    }
    out += '}';
    return;
  }
  const bool set = c.kind() == CollectionKind::set;
  out += set ? '{' : '[';
  const char* sep = "";
  for (const Term& item : c.items()) {
    out += sep;
    print_term(out, item);
    sep = set ? "," : ", ";
  }
  out += set ? '}' : ']';
}

void print_list(std::string& out, const Term& list) {
  out += '[';
  const Term* cursor = &list;
  bool first = true;
  while (cursor->is_cons()) {
    if (!first) out += ',';
    first = false;
    print_term(out, cursor->head());
    cursor = &cursor->tail();
  }
  if (!cursor->is_nil()) {
    out += '|';
    print_term(out, *cursor);
  }
  out += ']';
}

void print_expr(std::string& out, const Term& t) {
  const auto ops = t.operands();
  const Op op = t.op();
  if (op == Op::call) {
    out += atom_name(t.function());
    if (ops.empty()) return;  // math.pi, math.e: no parentheses (`math.e()` does not parse)
    out += '(';
    for (std::size_t i = 0; i < ops.size(); ++i) {
      if (i) out += ',';
      print_term(out, ops[i]);
    }
    out += ')';
    return;
  }
  if (op == Op::not_) {
    out += "not (";
    print_term(out, ops[0]);
    out += ')';
    return;
  }
  if (op == Op::neg) {
    out += "(-";
    print_term(out, ops[0]);
    out += ')';
    return;
  }
  out += '(';
  print_term(out, ops[0]);
  if (is_relational(op) || is_logical(op)) {
    out += ' ';
    out += op_text(op);
    out += ' ';
  } else {
    out += op_text(op);
  }
  print_term(out, ops[1]);
  out += ')';
}

void print_args_annots(std::string& out, const Term& t) {
  if (t.arity() > 0) {
    out += '(';
    bool first = true;
    for (const Term& a : t.args()) {
      if (!first) out += ',';
      first = false;
      print_term(out, a);
    }
    out += ')';
  }
  print_annots(out, t.annots());
}

void print_local(std::string& out, const Term& t) {
  out += atom_name(local_name(t.functor()));
  print_args_annots(out, t);
}

// ---- Plan, trigger and body terms ----

AtomId control_functor(int which) {
  static const AtomId ids[] = {intern(".if_then_else"), intern(".loop"), intern(".foreach"),
                               intern(".fork")};
  return ids[which];
}

void print_body_inner(std::string& out, const Term& body);

bool is_control_formula(const Term& t) {
  if (!t.is_structure()) return false;
  for (int i = 0; i < 4; ++i)
    if (t.functor() == control_functor(i)) return true;
  return false;
}

// A body argument of a control formula: without braces (Jason's PlanBody inside a plan).
void print_body_arg(std::string& out, const Term& t) {
  if (is_body_term(t)) {
    print_body_inner(out, t);
  } else {
    print_term(out, t);
  }
}

// In source form, if/while/for/forks as the statements they come from.
bool print_control_source(std::string& out, const Term& t) {
  if (!t.is_structure() || t.has_annots() || t.negated()) return false;
  const AtomId f = t.functor();
  auto block = [&](const Term& b) {
    out += " { ";
    print_body_arg(out, b);
    out += " }";
  };
  if (f == control_functor(0) && (t.arity() == 2 || t.arity() == 3)) {
    out += "if (";
    print_term(out, t.arg(0));
    out += ')';
    block(t.arg(1));
    if (t.arity() == 3) {
      out += " else";
      block(t.arg(2));
    }
    return true;
  }
  if ((f == control_functor(1) || f == control_functor(2)) && t.arity() == 2) {
    out += f == control_functor(1) ? "while (" : "for (";
    print_term(out, t.arg(0));
    out += ')';
    block(t.arg(1));
    return true;
  }
  if (f == control_functor(3) && t.arity() >= 3 && t.arg(0).is_atom()) {
    const bool all = atom_name(t.arg(0).atom_id()) == "and";
    for (std::size_t i = 1; i < t.arity(); ++i) {
      if (i > 1) out += all ? " |&| " : " ||| ";
      const Term& branch = t.arg(i);
      const bool bare = is_body_term(branch) && !is_empty_body_term(branch) &&
                        is_empty_body_term(branch.arg(1)) && !is_control_formula(branch.arg(0));
      if (!bare) out += '(';
      print_body_arg(out, branch);
      if (!bare) out += ')';
    }
    return true;
  }
  return false;
}

void print_formula(std::string& out, const Term& t) {
  if (is_step_term(t) && t.arg(0).is_atom()) {
    out += atom_name(t.arg(0).atom_id());
    print_term(out, t.arg(1));
    return;
  }
  if (source_form && print_control_source(out, t)) return;
  if (t.is_structure() && !t.has_annots() && !t.negated() && t.arity() >= 2 &&
      (t.functor() == control_functor(0) || t.functor() == control_functor(1) ||
       t.functor() == control_functor(2) || t.functor() == control_functor(3))) {
    out += atom_name(t.functor());
    out += '(';
    for (std::size_t i = 0; i < t.arity(); ++i) {
      if (i) out += ',';
      print_body_arg(out, t.arg(i));
    }
    out += ')';
    return;
  }
  print_term(out, t);
}

void print_body_inner(std::string& out, const Term& body) {
  const Term* cursor = &body;
  bool first = true;
  while (cursor->is_structure() && is_body_term(*cursor)) {
    if (!first) out += "; ";
    first = false;
    print_formula(out, cursor->arg(0));
    cursor = &cursor->arg(1);
  }
  if (!is_empty_body_term(*cursor)) {  // a variable as the rest: {H; R}
    if (!first) out += "; ";
    print_term(out, *cursor);
  }
}

void print_trigger_inner(std::string& out, const Term& trigger) {
  if (is_trigger_term(trigger) && trigger.arg(0).is_atom()) {
    out += atom_name(trigger.arg(0).atom_id());
    print_term(out, trigger.arg(1));
  } else {
    print_term(out, trigger);
  }
}

bool print_plan_like(std::string& out, const Term& t) {
  if (t.has_annots() || t.negated()) return false;
  // Read back as a term, a nested one always has its braces.
  const bool braces = source_form || form_of(t) == PlanForm::term;
  if (is_plan_term(t)) {
    if (braces) out += "{ ";
    print_plan_parts(out, t);
    out += braces ? " }" : ".";
    return true;
  }
  if (is_trigger_term(t)) {
    if (braces) out += "{ ";
    print_trigger_inner(out, t);
    if (braces) out += " }";
    return true;
  }
  if (is_body_term(t)) {
    if (is_empty_body_term(t)) {
      if (braces) out += "{ }";
      return true;
    }
    if (braces) out += "{ ";
    print_body_inner(out, t);
    if (braces) out += " }";
    return true;
  }
  if (is_step_term(t) && t.arg(0).is_atom()) {
    print_formula(out, t);
    return true;
  }
  return false;
}

}  // namespace

void print_plan_parts(std::string& out, const Term& plan) {
  const Term& label = plan.arg(0);
  if (!(label.is_atom() && label.atom_id() == nolabel_atom())) {
    out += '@';
    print_term(out, label);
    out += ' ';
  }
  print_trigger_inner(out, plan.arg(1));
  const Term& context = plan.arg(2);
  if (!(context.is_atom() && context.atom_id() == atoms::true_)) {
    out += " : ";
    print_term(out, context);
  }
  const Term& body = plan.arg(3);
  if (!is_empty_body_term(body)) {
    out += " <- ";
    print_body_arg(out, body);
  }
}

std::string format_number(double value) {
  if (std::fabs(value) < 9.2e18 && value == std::trunc(value)) {
    return std::to_string(static_cast<long long>(value));
  }
  return java_double(value);
}

static thread_local std::size_t term_print_cap = static_cast<std::size_t>(-1);  // PrintCap
static thread_local bool term_print_cut = false;

PrintCap::PrintCap(std::size_t max_bytes) : previous_(term_print_cap) {
  term_print_cap = max_bytes;
  term_print_cut = false;
}
PrintCap::~PrintCap() { term_print_cap = previous_; }
bool PrintCap::cut() const { return term_print_cut; }

void print_term(std::string& out, const Term& t) {
  if (out.size() >= term_print_cap) [[unlikely]] {
    term_print_cut = true;
    return;
  }
  // Structures nest one C++ frame per level: past max_print_depth the rest prints as "...",
  // so a term built a million levels deep at run time prints instead of overflowing the stack.
  thread_local std::size_t depth = 0;
  if (depth >= max_print_depth && (t.is_structure() || t.is_expr() || t.is_cons())) {
    out += "...";
    return;
  }
  struct Nest {
    Nest() { ++depth; }
    ~Nest() { --depth; }
  } nest;
  switch (t.kind()) {
    case TermKind::atom:
      if (is_body_functor(t.atom_id())) [[unlikely]] {  // the empty body
        if (source_form || form_of(t) == PlanForm::term) out += "{ }";
        return;
      }
      out += atom_name(t.atom_id());
      return;
    case TermKind::var:
      if (numbered_vars) {  // Name__7, Anon__7: distinct variables stay distinct when read back
        out += t.var_name() == atoms::anonymous || t.var_name() == atoms::nil
                   ? std::string_view("Anon")
                   : atom_name(t.var_name());
        out += "__";
        out += std::to_string(t.var_index());
        return;
      }
      if (t.var_name() == atoms::anonymous || t.var_name() == atoms::nil) {
        out += '_';
        out += std::to_string(t.var_index());
      } else {
        out += atom_name(t.var_name());
      }
      return;
    case TermKind::number:
      out += format_number(t.number_value());
      return;
    case TermKind::string:
      print_string(out, t.string_value());
      return;
    case TermKind::cons:
      print_list(out, t);
      return;
    case TermKind::expr:
      print_expr(out, t);
      return;
    case TermKind::object:
      print_collection(out, t);
      return;
    case TermKind::structure: {
      // Plan, trigger and body terms print as Jason prints them (and as they parse back).
      if (print_plan_like(out, t)) return;
      if (is_rule_term(t) && !t.has_annots()) {  // {a :- b}, as Jason prints rules
        out += "{ ";
        print_term(out, t.arg(0));
        out += " :- ";
        print_term(out, t.arg(1));
        out += " }";
        return;
      }
      if (has_namespace(t.functor())) [[unlikely]] {  // ns::~b(X), as Jason prints it
        out += atom_name(namespace_of(t.functor()));
        out += "::";
        if (t.negated()) out += '~';
        print_local(out, t);
        return;
      }
      if (t.functor() == atoms::ns_functor && t.arity() == 2 && !t.negated() && !t.has_annots()) {
        print_term(out, t.arg(0));  // NS::b, ns::X: a part still a variable
        out += "::";
        print_term(out, t.arg(1));
        return;
      }
      if (t.negated()) out += '~';
      if (t.functor() == avar_functor) {  // X[a], ~X: the variable and its annotations
        print_term(out, t.arg(0));
        print_annots(out, t.annots());
        return;
      }
      out += atom_name(t.functor());
      print_args_annots(out, t);
      return;
    }
  }
}

SourceForm::SourceForm(bool numbered) : previous_(source_form), previous_numbered_(numbered_vars) {
  source_form = true;
  numbered_vars = numbered;
}
SourceForm::~SourceForm() {
  source_form = previous_;
  numbered_vars = previous_numbered_;
}

std::string to_string(const Term& t) {
  std::string out;
  print_term(out, t);
  return out;
}

std::string to_display_string(const Term& t) {
  if (t.is_string()) return std::string(t.string_value());
  return to_string(t);
}

}  // namespace teamd
