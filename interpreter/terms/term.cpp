// Term construction, reference counting and the views over the node kinds.
#include "terms/term.h"

#include <bit>
#include <cstring>
#include <memory>

#include "terms/term_order.h"

namespace teamd {

bool is_arithmetic(Op op) { return op <= Op::neg || op == Op::call; }
bool is_relational(Op op) { return op >= Op::lt && op <= Op::univ; }
bool is_logical(Op op) { return op >= Op::and_ && op <= Op::not_; }

std::string_view op_text(Op op) {
  switch (op) {
    case Op::add: return "+";
    case Op::sub: return "-";
    case Op::mul: return "*";
    case Op::div: return "/";
    case Op::int_div: return " div ";
    case Op::mod: return " mod ";
    case Op::pow: return "**";
    case Op::neg: return "-";
    case Op::lt: return "<";
    case Op::le: return "<=";
    case Op::gt: return ">";
    case Op::ge: return ">=";
    case Op::eq: return "==";
    case Op::ne: return "\\==";
    case Op::unify: return "=";
    case Op::univ: return "=..";
    case Op::and_: return "&";
    case Op::or_: return "|";
    case Op::not_: return "not";
    case Op::call: return "";
  }
  return "?";
}

namespace {

// Nodes are created through these helpers only; the owning Term releases them.
template <typename NodeT>
std::unique_ptr<NodeT> new_node() {
  return std::make_unique<NodeT>();
}

void delete_node(const Node* node, TermKind kind) {
  switch (kind) {
    case TermKind::string:
      std::unique_ptr<const StringNode>(static_cast<const StringNode*>(node)).reset();
      break;
    case TermKind::structure:
      std::unique_ptr<const StructNode>(static_cast<const StructNode*>(node)).reset();
      break;
    case TermKind::cons:
      std::unique_ptr<const ConsNode>(static_cast<const ConsNode*>(node)).reset();
      break;
    case TermKind::expr:
      std::unique_ptr<const ExprNode>(static_cast<const ExprNode*>(node)).reset();
      break;
    default:
      break;
  }
}

// Freeing a node frees its children, whose destructors would recurse: a million-element
// list would overflow the stack. Nodes freed while one is being freed are queued instead
// and freed by the outermost call, one after the other.
// The queue lives on the outermost call's stack: a thread_local vector is destroyed before
// static objects are, and freeing a static term at exit then wrote into freed memory.
void destroy(const Node* node, TermKind kind) {
  thread_local std::vector<std::pair<const Node*, TermKind>>* draining = nullptr;
  if (draining) {
    draining->emplace_back(node, kind);
    return;
  }
  std::vector<std::pair<const Node*, TermKind>> queue;
  draining = &queue;
  delete_node(node, kind);
  while (!queue.empty()) {
    auto [next, next_kind] = queue.back();
    queue.pop_back();
    delete_node(next, next_kind);
  }
  draining = nullptr;
}

const Term& nil_term() {
  static const Term nil;
  return nil;
}

bool any_expr(std::span<const Term> terms) {
  for (const Term& t : terms)
    if (t.has_expr()) return true;
  return false;
}

bool all_ground(std::span<const Term> terms) {
  for (const Term& t : terms)
    if (!t.is_ground()) return false;
  return true;
}

}  // namespace

Term::Term(TermKind kind, const Node* node) noexcept
    : kind_(kind), aux_(0), bits_(reinterpret_cast<std::uint64_t>(node)) {}

Term::Term(const Term& other) noexcept
    : kind_(other.kind_), aux_(other.aux_), bits_(other.bits_) {
  retain();
}

Term::Term(Term&& other) noexcept : kind_(other.kind_), aux_(other.aux_), bits_(other.bits_) {
  other.kind_ = TermKind::atom;
  other.aux_ = 0;
  other.bits_ = atoms::nil;
}

Term& Term::operator=(const Term& other) noexcept {
  if (this != &other) {
    other.retain();
    release();
    kind_ = other.kind_;
    aux_ = other.aux_;
    bits_ = other.bits_;
  }
  return *this;
}

Term& Term::operator=(Term&& other) noexcept {
  if (this != &other) {
    release();
    kind_ = other.kind_;
    aux_ = other.aux_;
    bits_ = other.bits_;
    other.kind_ = TermKind::atom;
    other.aux_ = 0;
    other.bits_ = atoms::nil;
  }
  return *this;
}

Term::~Term() { release(); }

void Term::retain() const noexcept {
  if (has_node()) node()->refs.fetch_add(1, std::memory_order_relaxed);
}

void Term::release() noexcept {
  if (has_node() && node()->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    destroy(node(), kind_);
  }
}

Term Term::number(double value) noexcept {
  return Term(TermKind::number, 0, std::bit_cast<std::uint64_t>(value));
}

double Term::number_value() const noexcept { return std::bit_cast<double>(bits_); }

Term Term::string(std::string_view text) {
  auto node = new_node<StringNode>();
  node->text = std::string(text);
  return Term(TermKind::string, node.release());
}

Term Term::structure(AtomId functor, std::vector<Term> args, Term annots, bool negated) {
  if (args.empty() && annots.is_nil() && !negated) return atom(functor);
  auto node = new_node<StructNode>();
  node->functor = functor;
  node->negated = negated;
  node->ground = all_ground(args) && annots.is_ground();
  node->has_expr = any_expr(args) || annots.has_expr();
  node->args = std::move(args);
  node->annots = std::move(annots);
  return Term(TermKind::structure, node.release());
}

Term Term::cons(Term head, Term tail) {
  auto node = new_node<ConsNode>();
  node->ground = head.is_ground() && tail.is_ground();
  node->has_expr = head.has_expr() || tail.has_expr();
  node->head = std::move(head);
  node->tail = std::move(tail);
  return Term(TermKind::cons, node.release());
}

Term Term::list(std::span<const Term> items, Term tail) {
  Term result = std::move(tail);
  for (auto it = items.rbegin(); it != items.rend(); ++it) result = cons(*it, std::move(result));
  return result;
}

Term Term::expr(Op op, std::vector<Term> operands, AtomId function) {
  auto node = new_node<ExprNode>();
  node->op = op;
  node->function = function;
  node->ground = all_ground(operands);
  node->has_expr = true;
  node->operands = std::move(operands);
  return Term(TermKind::expr, node.release());
}

bool Term::is_ground() const noexcept {
  if (kind_ == TermKind::var) return false;
  return !has_node() || node()->ground;
}

bool Term::has_expr() const noexcept { return has_node() && node()->has_expr; }

std::string_view Term::string_value() const noexcept {
  return static_cast<const StringNode*>(node())->text;
}

const StructNode& Term::as_struct() const noexcept { return *static_cast<const StructNode*>(node()); }

AtomId Term::functor() const noexcept {
  if (kind_ == TermKind::structure) return as_struct().functor;
  if (kind_ == TermKind::atom) return atom_id();
  return atoms::nil;
}

std::size_t Term::arity() const noexcept {
  return kind_ == TermKind::structure ? as_struct().args.size() : 0;
}

std::span<const Term> Term::args() const noexcept {
  if (kind_ == TermKind::structure) return as_struct().args;
  return {};
}

const Term& Term::annots() const noexcept {
  return kind_ == TermKind::structure ? as_struct().annots : nil_term();
}

bool Term::negated() const noexcept {
  return kind_ == TermKind::structure && as_struct().negated;
}

const Term& Term::head() const noexcept { return static_cast<const ConsNode*>(node())->head; }
const Term& Term::tail() const noexcept { return static_cast<const ConsNode*>(node())->tail; }
Op Term::op() const noexcept { return static_cast<const ExprNode*>(node())->op; }
AtomId Term::function() const noexcept { return static_cast<const ExprNode*>(node())->function; }
std::span<const Term> Term::operands() const noexcept {
  return static_cast<const ExprNode*>(node())->operands;
}

std::vector<Term> list_items(const Term& list, Term* tail) {
  std::vector<Term> items;
  const Term* cursor = &list;
  while (cursor->is_cons()) {
    items.push_back(cursor->head());
    cursor = &cursor->tail();
  }
  if (tail) *tail = *cursor;
  return items;
}

Term add_annot(const Term& annots, const Term& annot) {
  std::vector<Term> items = list_items(annots);
  auto it = items.begin();
  for (; it != items.end(); ++it) {
    const int c = compare_terms(*it, annot);
    if (c == 0) return annots;
    if (c > 0) break;
  }
  items.insert(it, annot);
  return Term::list(items);
}

Term with_annots(const Term& literal, Term annots) {
  if (!literal.is_literal()) return literal;
  std::vector<Term> args(literal.args().begin(), literal.args().end());
  return Term::structure(literal.functor(), std::move(args), std::move(annots), literal.negated());
}

}  // namespace teamd
