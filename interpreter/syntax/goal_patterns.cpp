// Jason's goal-pattern directives (asSyntax/patterns/goal, from the DALT 2006 paper on
// declarative goals): each builds the text of the plans it adds, as Jason does, and changes
// the block's plans for the goal. See goal_patterns.h.
#include "syntax/goal_patterns.h"

#include <array>
#include <memory>
#include <string>

#include "logic/unify.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd::syntax {
namespace {

constexpr std::array<std::string_view, 9> pattern_names = {"dg", "bdg", "ebdg", "bc", "smc",
                                                           "rc", "omc", "mg",   "sga"};

// Variables by name, as Jason's unifier and its text-built plans see them: one index per
// name, a fresh one for each `_` (and `_Name`).
class NameTable {
 public:
  NameTable() = default;
  NameTable(std::vector<AtomId> names, std::uint32_t count)
      : names_(std::move(names)), count_(count) {}

  Term renamed(const Term& t) {
    switch (t.kind()) {
      case TermKind::var:
        return Term::var(index_of(t.var_name()), t.var_name());
      case TermKind::structure: {
        std::vector<Term> args;
        args.reserve(t.arity());
        for (const Term& a : t.args()) args.push_back(renamed(a));
        return Term::structure(t.functor(), std::move(args), renamed(t.annots()), t.negated());
      }
      case TermKind::cons:
        return Term::cons(renamed(t.head()), renamed(t.tail()));
      case TermKind::expr: {
        std::vector<Term> operands;
        for (const Term& o : t.operands()) operands.push_back(renamed(o));
        return Term::expr(t.op(), std::move(operands), t.function());
      }
      default:
        return t;
    }
  }
  std::uint32_t count() const { return count_; }
  const std::vector<AtomId>& names() const { return names_; }

 private:
  std::uint32_t index_of(AtomId name) {
    const std::string_view text = atom_name(name);
    if (!text.empty() && text[0] != '_') {
      for (std::uint32_t i = 0; i < names_.size(); ++i)
        if (names_[i] == name) return i;
    }
    names_.resize(count_ + 1, atoms::anonymous);
    names_[count_] = name;
    return count_++;
  }

  std::vector<AtomId> names_;
  std::uint32_t count_ = 0;
};

// Jason's `new Unifier().unifies(planGoal, goal)`: the two literals' variables are one
// where the names are the same.
bool unify_by_name(const Term& a, const Term& b) {
  NameTable table;
  const Term ra = table.renamed(a);
  const Term rb = table.renamed(b);
  Bindings env;
  env.allocate(table.count());
  return unify(ra, 0, rb, 0, env);
}

std::string pattern_text(const Term& t) {
  SourceForm form;
  return to_string(t);
}

class Expander {
 public:
  Expected<PatternExpansion> run(const Term& directive, const std::vector<PlanPtr>& block) {
    PatternExpansion out;
    if (!expand(directive, block, out)) return Error{error_};
    return out;
  }

 private:
  bool fail(std::string message) {
    error_ = std::move(message);
    return false;
  }

  // Adds the plan Jason parses from `source` (it has no source file, so no url).
  bool add(PatternExpansion& out, const std::string& source) {
    ParseResult<PlanPtr> parsed = parse_plan(source, "");
    if (!parsed.ok()) {
      std::string why = parsed.diagnostics.empty() ? "" : ": " + parsed.diagnostics.front().message;
      return fail("cannot build the plan '" + source + "'" + why);
    }
    out.plans.push_back(PatternPlan{*parsed.value, false});
    return true;
  }

  bool goal_arg(const Term& directive, std::size_t i, Term& goal) {
    const std::string name(atom_name(directive.functor()));
    if (directive.arity() <= i)
      return fail(name + " needs a goal as its argument " + std::to_string(i + 1));
    goal = directive.arg(i);
    if (!goal.is_literal())
      return fail("the argument " + std::to_string(i + 1) + " of " + name +
                  " must be a literal, not " + pattern_text(goal));
    return true;
  }

  bool arity(const Term& directive, std::size_t from, std::size_t to) {
    if (directive.arity() >= from && directive.arity() <= to) return true;
    const std::string name(atom_name(directive.functor()));
    return fail(name + " takes " + std::to_string(from) +
                (from == to ? "" : " or " + std::to_string(to)) + " arguments, not " +
                std::to_string(directive.arity()));
  }

  // The sub-directive of bc(g, D) and mg(g, D), or the default `fallback(g)`.
  bool sub_directive(const Term& directive, const std::string& fallback, const Term& goal,
                     Term& sub) {
    if (directive.arity() > 1) {
      sub = directive.arg(1);
      if (!sub.is_literal() || !is_goal_pattern(atom_name(sub.functor())))
        return fail(
            "the second argument of " + std::string(atom_name(directive.functor())) +
            " must be a goal-pattern directive (dg, bdg, ebdg, bc, smc, rc, omc, mg, sga), not " +
            pattern_text(sub));
      return true;
    }
    sub = Term::structure(intern(fallback), {goal});
    return true;
  }

  bool expand(const Term& d, const std::vector<PlanPtr>& block, PatternExpansion& out) {
    const std::string_view name = atom_name(d.functor());
    Term g;
    if (name == "dg" || name == "bdg") {
      if (!arity(d, 1, 1) || !goal_arg(d, 0, g)) return false;
      const std::string gs = pattern_text(g);
      if (!add(out, "+!" + gs + " : " + gs + ".") ||
          !add(out, "+!" + gs + " : .intend(" + gs + ")."))
        return false;
      for (const PlanPtr& p : block)
        out.plans.push_back(PatternPlan{with_test_of_goal(p, g), true});
      if (!add(out, "+" + gs + " <- .succeed_goal(" + gs + ").")) return false;
      return name == "dg" || add(out, "-!" + gs + " <- !" + gs + ".");
    }
    if (name == "ebdg") {
      if (!arity(d, 1, 1) || !goal_arg(d, 0, g)) return false;
      const std::string gs = pattern_text(g);
      if (!add(out, "+!" + gs + " : " + gs + ".")) return false;
      int i = 0;
      for (const PlanPtr& p : block) out.plans.push_back(PatternPlan{exclusive(p, g, i), true});
      return add(out, "-!" + gs + " <- !" + gs + ".") &&
             add(out, "+" + gs + " <- .abolish(p__f(_," + gs + ")); .succeed_goal(" + gs + ").") &&
             add(out, "-" + gs + " <- .abolish(p__f(_," + gs + ")).");
    }
    if (name == "bc" || name == "mg") {
      if (!arity(d, 1, 2) || !goal_arg(d, 0, g)) return false;
      Term sub;
      if (!sub_directive(d, name == "bc" ? "bdg" : "bc", g, sub) || !expand(sub, block, out))
        return false;
      const std::string gs = pattern_text(g);
      if (name == "bc") return add(out, "+!" + gs + " <- !" + gs + ".");
      // Jason adds the goal as an initial belief (without an annotation).
      NameTable table;
      Clause belief;
      belief.head = table.renamed(g);
      belief.body = Term::atom(atoms::true_);
      belief.var_count = table.count();
      out.beliefs.push_back(std::move(belief));
      return add(out, "-" + gs + " <- !" + gs + ".");
    }
    if (name == "smc" || name == "rc" || name == "omc") {
      if (!arity(d, name == "omc" ? 3 : 2, name == "omc" ? 3 : 2) || !goal_arg(d, 0, g))
        return false;
      if (!expand(Term::structure(intern("bc"), {g}), block, out)) return false;
      const std::string gs = pattern_text(g);
      const std::string a1 = pattern_text(d.arg(1));
      if (name == "smc") return add(out, "+" + a1 + " <- .fail_goal(" + gs + ").");
      if (name == "rc") return add(out, "-" + a1 + " <- .succeed_goal(" + gs + ").");
      // Jason 3.3.2's .intend/2 gives an intention's number, so this first plan never applies.
      return add(out, "+" + a1 + " : .intend(" + gs +
                          ",intention(_,[_,im(_,{+!G},_,_)|_])) <- .fail_goal(G).") &&
             add(out, "+" + a1 + " <- .drop_intention(" + gs + ").") &&
             add(out, "-" + pattern_text(d.arg(2)) + " <- .succeed_goal(" + gs + ").");
    }
    if (name == "sga") {
      if (!arity(d, 3, 3)) return false;
      if (!d.arg(0).is_string() || !d.arg(1).is_string())
        return fail(
            "sga expects a trigger and a context as strings and a goal: sga(\"+e\", \"c\", g)");
      if (!goal_arg(d, 2, g)) return false;
      const std::string t(d.arg(0).string_value());
      const std::string c(d.arg(1).string_value());
      const std::string gs = pattern_text(g);
      return add(out, t + " : not f__l(_) & (" + c + ") <- !f__g(" + gs + ").") &&
             add(out, t + " : f__l(_) & (" + c + ") <- +f__l(" + gs + ").") &&
             add(out, "+!f__g(" + gs + ") <- +f__l(" + gs + "); !" + gs + "; -f__l(" + gs + ").") &&
             add(out, "-!f__g(" + gs + ") <- -f__l(" + gs + ").") &&
             add(out, "-f__l(" + gs + ") : f__l(" + gs + ") <- !f__g(" + gs + ").");
    }
    return fail("unknown goal-pattern directive '" + std::string(name) + "'");
  }

  static bool for_goal(const Plan& p, const Term& goal) {
    return p.trigger.type == TriggerType::achieve && unify_by_name(p.trigger.literal, goal);
  }

  static Step test_step(const Plan& p) {
    Step test;
    test.kind = StepKind::test;
    test.term = p.trigger.literal;
    test.pos = p.body->empty() ? p.pos : p.body->back().pos;
    return test;
  }

  // dg: a plan for the goal (+! or -!) ends with `?goal` (the plan's own trigger literal).
  static PlanPtr with_test_of_goal(const PlanPtr& p, const Term& goal) {
    if (!for_goal(*p, goal)) return p;
    auto changed = std::make_shared<Plan>(*p);
    auto body = std::make_shared<Body>(*p->body);
    body->push_back(test_step(*p));
    changed->body = std::move(body);
    return changed;
  }

  // ebdg: the i-th plan for the goal becomes `+!g : not p__f(i,g) & c <- +p__f(i,g); b; ?g`,
  // so that each is tried once until the goal is believed.
  static PlanPtr exclusive(const PlanPtr& p, const Term& goal, int& i) {
    if (!for_goal(*p, goal)) return p;
    ++i;
    auto changed = std::make_shared<Plan>(*p);
    NameTable table(p->var_names, p->var_count);
    const Term flag = Term::structure(intern("p__f"), {Term::number(i), table.renamed(goal)});
    const Term not_flag = Term::expr(Op::not_, {flag});
    const bool no_context = p->context.is_atom() && p->context.atom_id() == atoms::true_;
    changed->context = no_context ? not_flag : Term::expr(Op::and_, {not_flag, p->context});
    auto body = std::make_shared<Body>();
    Step add_flag;
    add_flag.kind = StepKind::add_belief;
    add_flag.term = flag;
    add_flag.pos = p->body->empty() ? p->pos : p->body->front().pos;
    body->push_back(std::move(add_flag));
    body->insert(body->end(), p->body->begin(), p->body->end());
    body->push_back(test_step(*p));
    changed->body = std::move(body);
    changed->var_count = table.count();
    changed->var_names = table.names();
    return changed;
  }

  std::string error_;
};

}  // namespace

bool is_goal_pattern(std::string_view name) {
  for (std::string_view known : pattern_names)
    if (known == name) return true;
  return false;
}

Expected<PatternExpansion> expand_goal_pattern(const Term& directive,
                                               const std::vector<PlanPtr>& block) {
  return Expander().run(directive, block);
}

}  // namespace teamd::syntax
