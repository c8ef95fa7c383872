// Lowering: from the syntax tree to runtime terms, plans and clauses. Numbers the
// variables of each clause or plan 0..n-1 (each `_` and `_Name` a fresh one, as in Jason),
// tags steps and plans with source positions, and reports what the grammar accepts but
// the runtime cannot run (annotated internal actions, variable triggers, ...).
#pragma once

#include <array>
#include <boost/container/small_vector.hpp>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "program/program.h"
#include "syntax/ast.h"
#include "syntax/diagnostics.h"

namespace teamd::syntax {

// intern() through a small direct-mapped cache: a file names the same few functors and
// variables over and over, and the atom table takes a lock and a hash lookup per call.
class AtomCache {
 public:
  AtomId get(std::string_view text);

 private:
  struct Slot {
    std::string text;
    AtomId id = 0;
    bool valid = false;
  };
  std::array<Slot, 256> slots_;
};

// The variables of one clause, plan or standalone term, in order of first appearance.
class VarScope {
 public:
  // Variable names are interned through `atoms` when given.
  explicit VarScope(AtomCache* atoms = nullptr) : atoms_(atoms) {}
  // `name` must stay valid as long as the scope (it views the source).
  Term variable(std::string_view name, std::uint32_t offset);
  std::uint32_t count() const { return static_cast<std::uint32_t>(names_.size()); }
  std::vector<AtomId> names() const { return {names_.begin(), names_.end()}; }
  // Named variables (not `_...`) that occur once, with the offset of that occurrence.
  std::vector<std::pair<std::string, std::uint32_t>> singletons() const;
  // Counts one more occurrence of every named variable of `inner` (a sub-plan's scope)
  // that is also this scope's.
  void count_uses_in(const VarScope& inner);

 private:
  struct Named {
    std::string_view name;
    std::uint32_t index;
    std::uint32_t occurrences;
    std::uint32_t offset;
  };
  AtomId intern_name(std::string_view name) { return atoms_ ? atoms_->get(name) : intern(name); }

  AtomCache* atoms_;
  // Most clauses and plans have a handful of variables: no allocation for those.
  boost::container::small_vector<Named, 8> named_;
  boost::container::small_vector<AtomId, 8> names_;
};

// A number for a fresh namespace name (#Nname of a local one, nsN of include(F, Var)),
// process-wide as Jason's.
unsigned next_namespace_id();

class Lowering {
 public:
  Lowering(const SourceText& source, std::vector<Diagnostic>& diagnostics);

  Term term(const ast::Node& node, VarScope& scope);
  Clause clause(const ast::Clause& clause);
  InitialGoal goal(const ast::Goal& goal);
  PlanPtr plan(const ast::Plan& plan, bool warn_singletons);
  // A plan in `scope`: empty for a plan of the file, a copy of the enclosing plan's for a
  // sub-plan (whose variables continue the enclosing plan's numbering).
  PlanPtr plan_in(const ast::Plan& plan, bool warn_singletons, VarScope& scope);

  // { register_function("name", Arity, "rule") }: from now on `name(...)` of that arity
  // is an arithmetic function call.
  void add_function(AtomId name, std::uint32_t arity) {
    std::erase_if(functions_, [&](const auto& f) { return f.first == name; });
    functions_.emplace_back(name, arity);
  }

  // Namespaces (Jason's modules): the namespace of this file's literals (an include's
  // `ns`, a { begin namespace(ns) } block's), which `::b` and `this_ns` name too.
  AtomId current_namespace() const { return ns_; }
  void set_namespace(AtomId ns) { ns_ = ns_context_ = ns; }
  // Declares `ns` local to this file (a fresh name #Nns, as Jason's) or global again, and
  // gives the name a namespace written `ns` stands for here.
  AtomId declare_local(AtomId ns);
  void declare_global(AtomId ns);
  AtomId map_local(AtomId ns) const;
  // { begin namespace(ns) } ... { end }: the namespace inside the block.
  void begin_namespace(AtomId ns) {
    saved_ns_.push_back(ns_);
    set_namespace(ns);
  }
  bool end_namespace() {
    if (saved_ns_.empty()) return false;
    set_namespace(saved_ns_.back());
    saved_ns_.pop_back();
    return true;
  }

  SourcePos pos(std::uint32_t offset);
  void error(std::uint32_t offset, std::string message);
  void warning(std::uint32_t offset, std::string message);

 private:
  // Out of line, so that their buffers do not enlarge the frame of every term() call
  // (operator chains recurse through term() once per operator).
  [[gnu::noinline]] Term literal(const ast::Node& node, VarScope& scope);
  [[gnu::noinline]] Term list(const ast::Node& node, VarScope& scope);
  [[gnu::noinline]] Term annotated_var(const ast::Node& node, VarScope& scope);
  [[gnu::noinline]] Term lower_annots(const ast::Node& node, VarScope& scope);
  [[gnu::noinline]] Term namespaced(const ast::Node& node, Term plain, VarScope& scope);
  [[gnu::noinline]] Term relation(const ast::Node& node, VarScope& scope);
  AtomId written_namespace(const ast::Node& node);
  // A literal (or variable) where a belief, goal or trigger is required.
  Term required_literal(const ast::Node& node, VarScope& scope, const char* what);
  BodyPtr body(const ast::Body& steps, VarScope& scope);
  void append_step(Body& out, const ast::Step& step, VarScope& scope);
  void append_formula(Body& out, const ast::Step& step, VarScope& scope);
  void reject_control_action(const ast::Node& node);
  void warn_singletons(const VarScope& scope, const std::string& where);
  // The label, trigger, context and body of a plan, in `scope`'s variables.
  void plan_parts(Plan& out, const ast::Plan& plan, VarScope& scope);
  // {@l +!g : c <- b}, {+!g} and { a; b } as terms (terms/plan_term.h), in the enclosing
  // plan's variables: the text between the braces is parsed again as a plan.
  [[gnu::noinline]] Term plan_term(const ast::Node& node, VarScope& scope, bool body_only);

  const SourceText& source_;
  std::vector<Diagnostic>& diagnostics_;
  AtomId file_;
  AtomCache atoms_;
  std::vector<std::pair<AtomId, std::uint32_t>> functions_;
  std::uint32_t last_line_ = 1;    // the line of the last pos(), where the next is looked for first
  AtomId ns_ = atoms::default_ns;  // this file's (or block's) namespace
  AtomId ns_context_ = atoms::default_ns;         // what an unqualified literal here gets
  std::vector<std::pair<AtomId, AtomId>> local_;  // local namespace -> its #N name
  std::vector<AtomId> saved_ns_;                  // outside the open begin blocks
};

}  // namespace teamd::syntax
