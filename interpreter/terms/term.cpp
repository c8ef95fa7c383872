// Term construction, reference counting and the views over the node kinds.
#include "terms/term.h"

#include <bit>
#include <boost/container/small_vector.hpp>
#include <cstring>
#include <memory>

#include "terms/collection.h"
#include "terms/term_order.h"

namespace teamd {

bool is_arithmetic(Op op) { return op <= Op::neg || op == Op::call; }
bool is_relational(Op op) { return op >= Op::lt && op <= Op::univ; }
bool is_logical(Op op) { return op >= Op::and_ && op <= Op::not_; }

std::string_view op_text(Op op) {
  switch (op) {
    case Op::add:
      return "+";
    case Op::sub:
      return "-";
    case Op::mul:
      return "*";
    case Op::div:
      return "/";
    case Op::int_div:
      return " div ";
    case Op::mod:
      return " mod ";
    case Op::pow:
      return "**";
    case Op::neg:
      return "-";
    case Op::lt:
      return "<";
    case Op::le:
      return "<=";
    case Op::gt:
      return ">";
    case Op::ge:
      return ">=";
    case Op::eq:
      return "==";
    case Op::ne:
      return "\\==";
    case Op::unify:
      return "=";
    case Op::univ:
      return "=..";
    case Op::and_:
      return "&";
    case Op::or_:
      return "|";
    case Op::not_:
      return "not";
    case Op::call:
      return "";
  }
  return "?";
}

namespace {

// Nodes are created through these helpers only; the owning Term releases them.
template <typename NodeT>
std::unique_ptr<NodeT> new_node() {
  return std::make_unique<NodeT>();
}

// A structure node and its arguments in one block: the node, then `arity` terms.
struct StructBlock {
  StructNode* node;
  Term* args;
};
StructBlock new_struct_node(std::uint32_t arity) {
  void* block = ::operator new(StructNode::args_offset() + arity * sizeof(Term));
  auto* node = new (block) StructNode();
  node->arity = arity;
  return {node, node->args()};
}

ExprNode* new_expr_node(std::uint32_t count) {
  void* block = ::operator new(ExprNode::operands_offset() + count * sizeof(Term));
  auto* node = new (block) ExprNode();
  node->count = count;
  return node;
}

void delete_expr_node(const ExprNode* node) {
  Term* operands = const_cast<ExprNode*>(node)->operands();
  for (std::uint32_t i = 0; i < node->count; ++i) operands[i].~Term();
  node->~ExprNode();
  ::operator delete(const_cast<ExprNode*>(node));
}

void delete_struct_node(const StructNode* node) {
  Term* args = const_cast<StructNode*>(node)->args();
  for (std::uint32_t i = 0; i < node->arity; ++i) args[i].~Term();
  node->~StructNode();
  ::operator delete(const_cast<StructNode*>(node));
}

void delete_node(const Node* node, TermKind kind) {
  switch (kind) {
    case TermKind::string:
      std::unique_ptr<const StringNode>(static_cast<const StringNode*>(node)).reset();
      break;
    case TermKind::structure:
      delete_struct_node(static_cast<const StructNode*>(node));
      break;
    case TermKind::cons:
      std::unique_ptr<const ConsNode>(static_cast<const ConsNode*>(node)).reset();
      break;
    case TermKind::expr:
      delete_expr_node(static_cast<const ExprNode*>(node));
      break;
    case TermKind::object:
      std::unique_ptr<const ObjectNode>(static_cast<const ObjectNode*>(node)).reset();
      break;
    default:
      break;
  }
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

// The walk size of a node with these parts: 1 + their sizes, saturating (Term::size()).
// `annots` (a structure's) count unless empty.
std::uint32_t walk_size(std::span<const Term> parts, const Term* annots = nullptr) {
  std::uint64_t n = 1;
  for (const Term& t : parts) n += t.size();
  if (annots && !annots->is_nil()) n += annots->size();
  return n >= Term::max_size ? Term::max_size : static_cast<std::uint32_t>(n);
}

}  // namespace

Term::Term(const Node* node, TermKind kind, std::uint32_t size) noexcept
    : kind_(kind), aux_(size), bits_(reinterpret_cast<std::uint64_t>(node)) {}

// Freeing a node frees its children, whose destructors would recurse: a million-element
// list would overflow the stack. Nodes freed while one is being freed are queued instead
// and freed by the outermost call, one after the other.
void Term::destroy(const Node* node, TermKind kind) noexcept {
  // A pointer, not a thread_local vector: terms held in statics are freed at exit, after
  // thread_local objects are gone; a trivially destructible pointer is always usable.
  using Queue = boost::container::small_vector<std::pair<const Node*, TermKind>, 16>;
  thread_local Queue* active_queue = nullptr;
  if (active_queue) {
    active_queue->emplace_back(node, kind);
    return;
  }
  // The queue stays short (children are freed as soon as they are queued), so it lives
  // on the stack: freeing a parsed program allocated one per structure with children.
  Queue queue;
  active_queue = &queue;
  delete_node(node, kind);
  while (!queue.empty()) {
    auto [next, next_kind] = queue.back();
    queue.pop_back();
    delete_node(next, next_kind);
  }
  active_queue = nullptr;
}

Term Term::number(double value) noexcept {
  return Term(TermKind::number, 0, std::bit_cast<std::uint64_t>(value));
}

Term Term::string(std::string_view text) {
  auto node = new_node<StringNode>();
  node->text = std::string(text);
  return Term(node.release(), TermKind::string, 1);
}

Term Term::structure_moving(AtomId functor, std::span<Term> args, Term annots, bool negated) {
  if (args.empty() && annots.is_nil() && !negated) return atom(functor);
  const std::uint32_t size = walk_size(args, &annots);
  auto [node, slots] = new_struct_node(static_cast<std::uint32_t>(args.size()));
  node->functor = functor;
  node->negated = negated;
  node->ground = all_ground(args) && annots.is_ground();
  node->has_expr = any_expr(args) || annots.has_expr();
  for (std::size_t i = 0; i < args.size(); ++i) new (&slots[i]) Term(std::move(args[i]));
  node->annots = std::move(annots);
  return Term(node, TermKind::structure, size);
}

Term Term::structure(AtomId functor, std::span<const Term> args, Term annots, bool negated) {
  if (args.empty() && annots.is_nil() && !negated) return atom(functor);
  const std::uint32_t size = walk_size(args, &annots);
  auto [node, slots] = new_struct_node(static_cast<std::uint32_t>(args.size()));
  node->functor = functor;
  node->negated = negated;
  node->ground = all_ground(args) && annots.is_ground();
  node->has_expr = any_expr(args) || annots.has_expr();
  for (std::size_t i = 0; i < args.size(); ++i) new (&slots[i]) Term(args[i]);
  node->annots = std::move(annots);
  return Term(node, TermKind::structure, size);
}

Term Term::structure(AtomId functor, std::vector<Term> args, Term annots, bool negated) {
  return structure_moving(functor, std::span<Term>(args), std::move(annots), negated);
}

Term Term::cons(Term head, Term tail) {
  const std::uint64_t n = std::uint64_t{1} + head.size() + tail.size();
  const std::uint32_t size = n >= Term::max_size ? Term::max_size : static_cast<std::uint32_t>(n);
  auto node = new_node<ConsNode>();
  node->ground = head.is_ground() && tail.is_ground();
  node->has_expr = head.has_expr() || tail.has_expr();
  node->head = std::move(head);
  node->tail = std::move(tail);
  return Term(node.release(), TermKind::cons, size);
}

Term Term::list(std::span<const Term> items, Term tail) {
  Term result = std::move(tail);
  for (auto it = items.rbegin(); it != items.rend(); ++it) result = cons(*it, std::move(result));
  return result;
}

Term Term::expr(Op op, std::vector<Term> operands, AtomId function) {
  return expr_moving(op, std::span<Term>(operands), function);
}

Term Term::expr_moving(Op op, std::span<Term> operands, AtomId function) {
  const std::uint32_t size = walk_size(operands);
  ExprNode* node = new_expr_node(static_cast<std::uint32_t>(operands.size()));
  node->op = op;
  node->function = function;
  node->ground = all_ground(operands);
  node->has_expr = true;
  Term* slots = node->operands();
  for (std::size_t i = 0; i < operands.size(); ++i) new (&slots[i]) Term(std::move(operands[i]));
  return Term(node, TermKind::expr, size);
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
  // A proper list keeps its cells from the insertion point on (terms are immutable): only
  // the cells before it and the new one are built, without a vector (every message's
  // source(S) and every belief's annotations come through here).
  boost::container::small_vector<Term, 8> before;
  const Term* at = &annots;
  for (; at->is_cons(); at = &at->tail()) {
    const int order = compare_terms(at->head(), annot);
    if (order == 0) return annots;
    if (order > 0) break;
    before.push_back(at->head());
  }
  const Term* end = at;
  while (end->is_cons()) end = &end->tail();
  if (end->is_nil()) {
    Term rest = Term::cons(annot, *at);
    if (before.empty()) return rest;
    return Term::list(std::span<const Term>(before.data(), before.size()), std::move(rest));
  }
  // An open or improper tail is dropped, as the list of the items is rebuilt.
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
  return Term::structure(literal.functor(), literal.args(), std::move(annots), literal.negated());
}

}  // namespace teamd
