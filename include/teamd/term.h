// Terms, the values agents reason about and what percepts, actions and messages are made
// of: atoms, numbers, strings, structures with annotations, lists. A Term is a 16-byte value
// (a kind, a small payload or a pointer to a shared, reference-counted, immutable node);
// copying one copies a pointer. Build them with the static makers (Term::structure ...),
// read them with the accessors, print them as Jason does (to_string).
//
// Each term knows its size as a walk sees it (size()): shared sub-terms count every time.
// Thread-safe to share across threads (atomic reference counts, nodes never change, but for
// the collections of .set/.queue/.map, which guard their contents). The accessors and
// reference counting are inline: unification and resolution call them for every sub-term,
// so the nodes' layout (namespace detail) is in this header, but it is not API.
#pragma once

#include <teamd/atom.h>

#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace teamd {

enum class TermKind : std::uint8_t {
  atom,       // payload: AtomId ("[]" is the empty list)
  var,        // payload: index within its clause or plan; aux: name atom
  number,     // payload: double (Jason's numbers are all doubles)
  string,     // node: StringNode
  structure,  // node: StructNode (also literals with annotations or strong negation)
  cons,       // node: ConsNode, a list cell [head|tail]
  expr,       // node: ExprNode, an arithmetic, relational or logical expression
  object,     // node: ObjectNode, a set, queue or map of .set/.queue/.map
};

// Operators of expression nodes. `call` applies an arithmetic function (math.abs, .length).
enum class Op : std::uint8_t {
  add,
  sub,
  mul,
  div,
  int_div,
  mod,
  pow,
  neg,
  lt,
  le,
  gt,
  ge,
  eq,
  ne,
  unify,
  univ,
  and_,
  or_,
  not_,
  call,
};

namespace detail {
struct Node;
struct StructNode;
}  // namespace detail
struct ObjectNode;
enum class CollectionKind : std::uint8_t;

class Term {
 public:
  Term() noexcept : kind_(TermKind::atom), aux_(0), bits_(atoms::nil) {}
  Term(const Term& other) noexcept : kind_(other.kind_), aux_(other.aux_), bits_(other.bits_) {
    retain();
  }
  Term(Term&& other) noexcept : kind_(other.kind_), aux_(other.aux_), bits_(other.bits_) {
    other.kind_ = TermKind::atom;
    other.aux_ = 0;
    other.bits_ = atoms::nil;
  }
  Term& operator=(const Term& other) noexcept {
    other.retain();  // before release: `other` may be held by this term's node
    release();
    kind_ = other.kind_;
    aux_ = other.aux_;
    bits_ = other.bits_;
    return *this;
  }
  Term& operator=(Term&& other) noexcept {
    if (this != &other) {
      const TermKind kind = other.kind_;
      const std::uint32_t aux = other.aux_;
      const std::uint64_t bits = other.bits_;
      other.kind_ = TermKind::atom;
      other.aux_ = 0;
      other.bits_ = atoms::nil;
      release();
      kind_ = kind;
      aux_ = aux;
      bits_ = bits;
    }
    return *this;
  }
  ~Term() { release(); }

  static Term atom(AtomId id) noexcept { return Term(TermKind::atom, 0, id); }
  static Term atom(std::string_view name) { return atom(intern(name)); }
  // The same atom as Jason holds an atom written as an operand of a relational operator
  // (`Z = a`): a literal object, which .structure accepts (an argument `f(a)` is not).
  // Equal to the plain atom in every other respect.
  static Term literal_atom(AtomId id) noexcept { return Term(TermKind::atom, 1, id); }
  bool is_literal_atom() const noexcept { return kind_ == TermKind::atom && aux_ == 1; }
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
  // The same from a braced list (`{Term::atom(a)}`: no vector allocated for it).
  static Term structure(AtomId functor, std::initializer_list<Term> args, Term annots = Term(),
                        bool negated = false) {
    return structure(functor, std::span<const Term>(args.begin(), args.size()), std::move(annots),
                     negated);
  }
  // The same from a span of arguments (copied) or a vector whose elements are moved.
  static Term structure(AtomId functor, std::span<const Term> args, Term annots, bool negated);
  static Term structure_moving(AtomId functor, std::span<Term> args, Term annots, bool negated);
  static Term cons(Term head, Term tail);
  static Term list(std::span<const Term> items, Term tail = Term());
  static Term list(std::initializer_list<Term> items, Term tail = Term()) {
    return list(std::span<const Term>(items.begin(), items.size()), std::move(tail));
  }
  static Term expr(Op op, std::vector<Term> operands, AtomId function = atoms::nil);
  // The same from a span whose elements are moved.
  static Term expr_moving(Op op, std::span<Term> operands, AtomId function = atoms::nil);

  TermKind kind() const noexcept { return kind_; }
  bool is_atom() const noexcept { return kind_ == TermKind::atom; }
  bool is_var() const noexcept { return kind_ == TermKind::var; }
  bool is_number() const noexcept { return kind_ == TermKind::number; }
  bool is_string() const noexcept { return kind_ == TermKind::string; }
  bool is_structure() const noexcept { return kind_ == TermKind::structure; }
  bool is_cons() const noexcept { return kind_ == TermKind::cons; }
  bool is_expr() const noexcept { return kind_ == TermKind::expr; }
  bool is_object() const noexcept { return kind_ == TermKind::object; }
  bool is_nil() const noexcept { return kind_ == TermKind::atom && bits_ == atoms::nil; }
  bool is_list() const noexcept { return is_nil() || is_cons(); }
  // Atoms and structures: the things that can be beliefs, goals and triggers.
  bool is_literal() const noexcept { return is_atom() || is_structure(); }
  inline bool is_ground() const noexcept;
  // True when an expression is inside (so resolving may evaluate something).
  inline bool has_expr() const noexcept;
  // Ground and free of expressions: resolving returns the term itself.
  bool is_plain() const noexcept { return is_ground() && !has_expr(); }

  AtomId atom_id() const noexcept { return static_cast<AtomId>(bits_); }
  inline double number_value() const noexcept;
  std::uint32_t var_index() const noexcept { return static_cast<std::uint32_t>(bits_); }
  AtomId var_name() const noexcept { return aux_; }
  inline std::string_view string_value() const noexcept;

  // Literal view (atoms answer as functor with no args and no annots).
  inline AtomId functor() const noexcept;
  inline std::size_t arity() const noexcept;
  inline std::span<const Term> args() const noexcept;
  const Term& arg(std::size_t i) const noexcept { return args()[i]; }
  inline const Term& annots() const noexcept;  // a list term, nil when none
  inline bool negated() const noexcept;
  bool has_annots() const noexcept { return !annots().is_nil(); }

  // Cons view.
  inline const Term& head() const noexcept;
  inline const Term& tail() const noexcept;

  // Expression view.
  inline Op op() const noexcept;
  inline AtomId function() const noexcept;  // for Op::call
  inline std::span<const Term> operands() const noexcept;

  // Nodes a walk (print, unify, copy, compare, hash) visits: 1 for an atom, number or
  // variable, 1 + the sizes of the parts for the others, shared parts counted each time
  // they are reached, so f(T, T) is 2 * size(T) + 1. Saturates at max_size; O(1).
  static constexpr std::uint32_t max_size = 0xffffffffu;
  std::uint32_t size() const noexcept { return has_node() ? aux_ : 1; }
  // Object view (the interpreter's collections).
  const ObjectNode& object_node() const noexcept {
    return *reinterpret_cast<const ObjectNode*>(bits_);
  }

  // Identity of the representation: same node or same payload (no deep compare).
  bool same_as(const Term& other) const noexcept {
    return kind_ == other.kind_ && bits_ == other.bits_ && aux_ == other.aux_;
  }

 private:
  Term(TermKind kind, std::uint32_t aux, std::uint64_t bits) noexcept
      : kind_(kind), aux_(aux), bits_(bits) {}
  // A node-kind term; `size` is its walk size (kept in aux_, which only variables use). The
  // node comes first: Term(kind, 0, id) must stay the payload constructor.
  Term(const detail::Node* node, TermKind kind, std::uint32_t size) noexcept;
  friend Term make_collection(CollectionKind kind);
  bool has_node() const noexcept { return kind_ >= TermKind::string; }
  const detail::Node* node() const noexcept { return reinterpret_cast<const detail::Node*>(bits_); }
  inline const detail::StructNode& as_struct() const noexcept;
  inline void retain() const noexcept;
  inline void release() noexcept;
  // Frees a node whose last reference went (iteratively: deep terms cost no stack).
  static void destroy(const detail::Node* node, TermKind kind) noexcept;

  TermKind kind_;
  std::uint32_t aux_;   // a variable's name; a node's walk size (size())
  std::uint64_t bits_;  // AtomId, var index, double bits, or node pointer
};

static_assert(sizeof(Term) == 16);

// The layout of the shared nodes (not API: read terms through Term's accessors). Immutable
// after construction; `ground` caches whether any variable is inside.
namespace detail {
struct Node {
  mutable std::atomic<std::uint32_t> refs{1};
  bool ground = true;
  bool has_expr = false;
};
struct StringNode : Node {
  std::string text;
};
// The arguments are stored right after the node, in the same allocation (one malloc
// per structure); args() views them.
struct StructNode : Node {
  AtomId functor = atoms::nil;
  bool negated = false;
  std::uint32_t arity = 0;
  Term annots;
  Term* args() noexcept {
    return reinterpret_cast<Term*>(reinterpret_cast<char*>(this) + args_offset());
  }
  const Term* args() const noexcept {
    return reinterpret_cast<const Term*>(reinterpret_cast<const char*>(this) + args_offset());
  }
  static constexpr std::size_t args_offset() noexcept {
    return (sizeof(StructNode) + alignof(Term) - 1) / alignof(Term) * alignof(Term);
  }
};
struct ConsNode : Node {
  Term head;
  Term tail;
};
// The operands, like a structure's arguments, follow the node in its allocation.
struct ExprNode : Node {
  Op op = Op::add;
  AtomId function = atoms::nil;
  std::uint32_t count = 0;
  Term* operands() noexcept {
    return reinterpret_cast<Term*>(reinterpret_cast<char*>(this) + operands_offset());
  }
  const Term* operands() const noexcept {
    return reinterpret_cast<const Term*>(reinterpret_cast<const char*>(this) + operands_offset());
  }
  static constexpr std::size_t operands_offset() noexcept {
    return (sizeof(ExprNode) + alignof(Term) - 1) / alignof(Term) * alignof(Term);
  }
};

inline const Term nil_term{};
}  // namespace detail

inline void Term::retain() const noexcept {
  if (has_node()) node()->refs.fetch_add(1, std::memory_order_relaxed);
}

inline void Term::release() noexcept {
  if (!has_node()) return;
  // The only reference (no other thread can be copying it): no atomic read-modify-write.
  if (node()->refs.load(std::memory_order_acquire) == 1 ||
      node()->refs.fetch_sub(1, std::memory_order_acq_rel) == 1)
    destroy(node(), kind_);
}

inline bool Term::is_ground() const noexcept {
  if (kind_ == TermKind::var) return false;
  return !has_node() || node()->ground;
}
inline bool Term::has_expr() const noexcept { return has_node() && node()->has_expr; }
inline double Term::number_value() const noexcept { return std::bit_cast<double>(bits_); }
inline std::string_view Term::string_value() const noexcept {
  return static_cast<const detail::StringNode*>(node())->text;
}
inline const detail::StructNode& Term::as_struct() const noexcept {
  return *static_cast<const detail::StructNode*>(node());
}
inline AtomId Term::functor() const noexcept {
  if (kind_ == TermKind::structure) return as_struct().functor;
  if (kind_ == TermKind::atom) return atom_id();
  return atoms::nil;
}
inline std::size_t Term::arity() const noexcept {
  return kind_ == TermKind::structure ? as_struct().arity : 0;
}
inline std::span<const Term> Term::args() const noexcept {
  if (kind_ == TermKind::structure) return {as_struct().args(), as_struct().arity};
  return {};
}
inline const Term& Term::annots() const noexcept {
  return kind_ == TermKind::structure ? as_struct().annots : detail::nil_term;
}
inline bool Term::negated() const noexcept {
  return kind_ == TermKind::structure && as_struct().negated;
}
inline const Term& Term::head() const noexcept {
  return static_cast<const detail::ConsNode*>(node())->head;
}
inline const Term& Term::tail() const noexcept {
  return static_cast<const detail::ConsNode*>(node())->tail;
}
inline Op Term::op() const noexcept { return static_cast<const detail::ExprNode*>(node())->op; }
inline AtomId Term::function() const noexcept {
  return static_cast<const detail::ExprNode*>(node())->function;
}
inline std::span<const Term> Term::operands() const noexcept {
  const auto* expr = static_cast<const detail::ExprNode*>(node());
  return {expr->operands(), expr->count};
}

// Builds the list of a literal's annotations with `annot` added in Jason's order
// (annotations are kept sorted and without duplicates).
Term add_annot(const Term& annots, const Term& annot);
// The literal with its annotations replaced.
Term with_annots(const Term& literal, Term annots);
// The list's items (stops at a non-list tail, which is returned through `tail` if given).
std::vector<Term> list_items(const Term& list, Term* tail = nullptr);

// Jason's standard order of terms (.sort, .min, .setof): numbers < strings < lists < atoms
// and structures < variables; literals by functor, negation, arguments, arity, then
// annotations. Negative, zero or positive as `a` sorts before, with or after `b`.
int compare_in_jason_order(const Term& a, const Term& b);

// Printing exactly as Jason prints terms (agents' output is compared with Jason's line by
// line): `f(a,"s",2.5,[1,2])[source(self)]`, integral numbers as longs.

// Appends the Jason text of `t` to `out`.
void print_term(std::string& out, const Term& t);
std::string to_string(const Term& t);
// As `.print` shows an argument: strings without quotes, everything else as to_string.
std::string to_display_string(const Term& t);
// Java's Double.toString, except that integral values print as longs (Jason's rule).
std::string format_number(double value);

}  // namespace teamd
