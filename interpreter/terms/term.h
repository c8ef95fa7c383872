// Immutable AgentSpeak terms: a 16-byte value (kind, small payload, or a pointer to a
// shared, reference-counted node). Copying a term copies a pointer; sub-terms are shared.
// Thread-safe to share across threads (atomic reference counts, nodes never change).
#pragma once

#include <atomic>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "terms/atom.h"

namespace teamd {

enum class TermKind : std::uint8_t {
  atom,    // payload: AtomId ("[]" is the empty list)
  var,     // payload: index within its clause or plan; aux: name atom
  number,  // payload: double (Jason's numbers are all doubles)
  string,  // node: StringNode
  structure,  // node: StructNode (also literals with annotations or strong negation)
  cons,    // node: ConsNode, a list cell [head|tail]
  expr,    // node: ExprNode, an arithmetic, relational or logical expression
};

// Operators of expression nodes. `call` applies an arithmetic function (math.abs, .length).
enum class Op : std::uint8_t {
  add, sub, mul, div, int_div, mod, pow, neg,
  lt, le, gt, ge, eq, ne, unify, univ,
  and_, or_, not_,
  call,
};
bool is_arithmetic(Op op);
bool is_relational(Op op);
bool is_logical(Op op);
std::string_view op_text(Op op);

struct Node;
struct StructNode;
struct ConsNode;
struct StringNode;
struct ExprNode;

class Term {
 public:
  Term() noexcept : kind_(TermKind::atom), aux_(0), bits_(atoms::nil) {}
  Term(const Term& other) noexcept;
  Term(Term&& other) noexcept;
  Term& operator=(const Term& other) noexcept;
  Term& operator=(Term&& other) noexcept;
  ~Term();

  static Term atom(AtomId id) noexcept { return Term(TermKind::atom, 0, id); }
  static Term atom(std::string_view name) { return atom(intern(name)); }
  static Term number(double value) noexcept;
  static Term var(std::uint32_t index, AtomId name) noexcept {
    return Term(TermKind::var, name, index);
  }
  static Term string(std::string_view text);
  static Term nil() noexcept { return Term(); }
  // A literal or structure. Normalises a bare atom (no args, no annots, not negated)
  // to an atom term. `annots` must be a list term (or nil).
  static Term structure(AtomId functor, std::vector<Term> args, Term annots = Term(),
                        bool negated = false);
  static Term cons(Term head, Term tail);
  static Term list(std::span<const Term> items, Term tail = Term());
  static Term list(std::initializer_list<Term> items, Term tail = Term()) {
    return list(std::span<const Term>(items.begin(), items.size()), std::move(tail));
  }
  static Term expr(Op op, std::vector<Term> operands, AtomId function = atoms::nil);

  TermKind kind() const noexcept { return kind_; }
  bool is_atom() const noexcept { return kind_ == TermKind::atom; }
  bool is_var() const noexcept { return kind_ == TermKind::var; }
  bool is_number() const noexcept { return kind_ == TermKind::number; }
  bool is_string() const noexcept { return kind_ == TermKind::string; }
  bool is_structure() const noexcept { return kind_ == TermKind::structure; }
  bool is_cons() const noexcept { return kind_ == TermKind::cons; }
  bool is_expr() const noexcept { return kind_ == TermKind::expr; }
  bool is_nil() const noexcept { return kind_ == TermKind::atom && bits_ == atoms::nil; }
  bool is_list() const noexcept { return is_nil() || is_cons(); }
  // Atoms and structures: the things that can be beliefs, goals and triggers.
  bool is_literal() const noexcept { return is_atom() || is_structure(); }
  bool is_ground() const noexcept;
  // True when an expression is inside (so resolving may evaluate something).
  bool has_expr() const noexcept;
  // Ground and free of expressions: resolving returns the term itself.
  bool is_plain() const noexcept { return is_ground() && !has_expr(); }

  AtomId atom_id() const noexcept { return static_cast<AtomId>(bits_); }
  double number_value() const noexcept;
  std::uint32_t var_index() const noexcept { return static_cast<std::uint32_t>(bits_); }
  AtomId var_name() const noexcept { return aux_; }
  std::string_view string_value() const noexcept;

  // Literal view (atoms answer as functor with no args and no annots).
  AtomId functor() const noexcept;
  std::size_t arity() const noexcept;
  std::span<const Term> args() const noexcept;
  const Term& arg(std::size_t i) const noexcept { return args()[i]; }
  const Term& annots() const noexcept;  // a list term, nil when none
  bool negated() const noexcept;
  bool has_annots() const noexcept { return !annots().is_nil(); }

  // Cons view.
  const Term& head() const noexcept;
  const Term& tail() const noexcept;

  // Expression view.
  Op op() const noexcept;
  AtomId function() const noexcept;  // for Op::call
  std::span<const Term> operands() const noexcept;

  // Identity of the representation: same node or same payload (no deep compare).
  bool same_as(const Term& other) const noexcept {
    return kind_ == other.kind_ && bits_ == other.bits_ && aux_ == other.aux_;
  }

 private:
  Term(TermKind kind, std::uint32_t aux, std::uint64_t bits) noexcept
      : kind_(kind), aux_(aux), bits_(bits) {}
  explicit Term(TermKind kind, const Node* node) noexcept;
  bool has_node() const noexcept { return kind_ >= TermKind::string; }
  const Node* node() const noexcept { return reinterpret_cast<const Node*>(bits_); }
  const StructNode& as_struct() const noexcept;
  void retain() const noexcept;
  void release() noexcept;

  TermKind kind_;
  std::uint32_t aux_;
  std::uint64_t bits_;  // AtomId, var index, double bits, or node pointer
};

static_assert(sizeof(Term) == 16);

// Nodes: immutable after construction; `ground` caches whether any variable is inside.
struct Node {
  mutable std::atomic<std::uint32_t> refs{1};
  bool ground = true;
  bool has_expr = false;
};
struct StringNode : Node {
  std::string text;
};
struct StructNode : Node {
  AtomId functor = atoms::nil;
  bool negated = false;
  std::vector<Term> args;
  Term annots;
};
struct ConsNode : Node {
  Term head;
  Term tail;
};
struct ExprNode : Node {
  Op op = Op::add;
  AtomId function = atoms::nil;
  std::vector<Term> operands;
};

// Builds the list of a literal's annotations with `annot` added in Jason's order
// (annotations are kept sorted and without duplicates).
Term add_annot(const Term& annots, const Term& annot);
// The literal with its annotations replaced.
Term with_annots(const Term& literal, Term annots);
// The list's items (stops at a non-list tail, which is returned through `tail` if given).
std::vector<Term> list_items(const Term& list, Term* tail = nullptr);

}  // namespace teamd
