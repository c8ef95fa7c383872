// Lowering: from the syntax tree to runtime terms, plans and clauses. Numbers the
// variables of each clause or plan 0..n-1 (each `_` and `_Name` a fresh one, as in Jason),
// tags steps and plans with source positions, and reports what the grammar accepts but
// the runtime cannot run (annotated internal actions, variable triggers, ...).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/container/small_vector.hpp>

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
  // A literal (or variable) where a belief, goal or trigger is required.
  Term required_literal(const ast::Node& node, VarScope& scope, const char* what);
  BodyPtr body(const ast::Body& steps, VarScope& scope);
  void append_step(Body& out, const ast::Step& step, VarScope& scope);
  void append_formula(Body& out, const ast::Step& step, VarScope& scope);
  void reject_control_action(const ast::Node& node);
  void warn_singletons(const VarScope& scope, const std::string& where);


  const SourceText& source_;
  std::vector<Diagnostic>& diagnostics_;
  AtomId file_;
  AtomCache atoms_;
  std::vector<std::pair<AtomId, std::uint32_t>> functions_;
  std::uint32_t last_line_ = 1;  // the line of the last pos(), where the next is looked for first
};

}  // namespace teamd::syntax
