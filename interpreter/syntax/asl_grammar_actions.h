// Semantic actions of the AgentSpeak grammar: they build ast::Node trees without the
// nested wrapper types that X3's automatic attributes would give one per precedence level.
// Child nodes are copied into the tracker's arena as they are attached to their parent.
// Included by asl_grammar_def.h only.
#pragma once

#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <boost/fusion/include/at_c.hpp>
#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <string>
#include <utility>
#include <vector>

#include "syntax/ast.h"

namespace teamd::syntax::parser::actions {

namespace x3 = boost::spirit::x3;
using boost::fusion::at_c;
using x3::_attr;
using x3::_val;

// Operator chains (1+1+...+1) nest without brackets, so the pre-scan cannot bound them:
// every node-building action checks the tree height against the tracker's limit.
template <class Context>
void check_depth(const Context& ctx, const ast::Node& node) {
  const auto& tracker = x3::get<x3::error_handler_tag>(ctx).get();
  if (node.depth <= tracker.max_depth) return;
  boost::throw_exception(x3::expectation_failure<const char*>(
      x3::_where(ctx).begin(),
      "\x01term nested more than " + std::to_string(tracker.max_depth) + " levels deep"));
}

inline void raise_depth(ast::Node& parent, const ast::Node& child) {
  if (child.depth + 1 > parent.depth) parent.depth = child.depth + 1;
}

template <class Context>
Arena& arena_of(const Context& ctx) {
  return *x3::get<x3::error_handler_tag>(ctx).get().arena;
}
// Attaches a copy of `item`, placed in the arena, at the end of `list`.
template <class T>
void append(Arena& arena, ast::ArenaList<T>& list, const T& item) {
  list.push_back(arena.make(item));
}

inline auto const assign = [](auto& ctx) { _val(ctx) = std::move(_attr(ctx)); };

// Operator precedence, loosest first: | & not relational (+ -) (* / div mod) **.
inline int precedence(Op op) {
  switch (op) {
    case Op::or_:
      return 1;
    case Op::and_:
      return 2;
    case Op::not_:
      return 3;
    case Op::add:
    case Op::sub:
      return 5;
    case Op::mul:
    case Op::div:
    case Op::int_div:
    case Op::mod:
      return 6;
    case Op::pow:
      return 7;
    default:
      return 4;  // relational
  }
}
// Jason's grammar makes | & ** right-recursive; the others are left-associative.
inline bool right_associative(Op op) { return op == Op::or_ || op == Op::and_ || op == Op::pow; }

// Builds an expression from `[not]* operand (operator [not]* operand)*` by operator
// precedence in one rule, instead of one X3 rule (and temporary node) per level.
struct ExprBuilder {
  struct Pending {
    Op op;
    int precedence;
    std::uint32_t offset;  // where a prefix `not` was written
  };
  ExprBuilder() {}  // user-provided: see ast::Node
  ast::Node first;  // the only operand, until an operator arrives
  bool has_first = false;
  boost::container::small_vector<ast::Node, 4> operands;
  boost::container::small_vector<Pending, 4> ops;

  void spill_first() {
    if (!has_first) return;
    operands.push_back(first);
    has_first = false;
  }
  void add_operand(const ast::Node& node) {
    if (!has_first && operands.empty() && ops.empty()) {
      first = node;
      has_first = true;
      return;
    }
    spill_first();
    operands.push_back(node);
  }
  // Pops one operator and combines its operands; returns the new node's depth.
  std::uint32_t reduce(Arena& arena) {
    const Pending top = ops.back();
    ops.pop_back();
    ast::Node node;
    if (top.op == Op::not_) {
      node.kind = ast::NodeKind::unary;
      node.op = Op::not_;
      node.id_first = static_cast<int>(top.offset);
      node.depth = operands.back().depth + 1;
      append(arena, node.args, operands.back());
      operands.back() = node;
    } else {
      // The left operand's slot receives the new node.
      const ast::Node& left = operands[operands.size() - 2];
      const ast::Node& right = operands.back();
      raise_depth(node, left);
      raise_depth(node, right);
      node.kind = ast::NodeKind::binary;
      node.op = top.op;
      node.id_first = left.id_first;
      node.id_last = right.id_last;
      append(arena, node.args, left);
      append(arena, node.args, right);
      operands.pop_back();
      operands.back() = node;
    }
    return operands.back().depth;
  }
  std::uint32_t add_operator(Arena& arena, Op op) {
    spill_first();
    const int p = precedence(op);
    std::uint32_t depth = 0;
    while (!ops.empty() &&
           (ops.back().precedence > p || (ops.back().precedence == p && !right_associative(op))))
      depth = std::max(depth, reduce(arena));
    ops.push_back(Pending{op, p, 0});
    return depth;
  }
  void finish_into(Arena& arena, ast::Node& target) {
    if (has_first) {
      target = first;
      return;
    }
    while (!ops.empty()) reduce(arena);
    target = operands.back();
  }
};

template <class Context>
void check_depth_value(const Context& ctx, std::uint32_t depth) {
  ast::Node probe;
  probe.depth = depth;
  check_depth(ctx, probe);
}

inline auto const on_operand = [](auto& ctx) { _val(ctx).add_operand(_attr(ctx)); };
inline auto const on_operator = [](auto& ctx) {
  check_depth_value(ctx, _val(ctx).add_operator(arena_of(ctx), _attr(ctx)));
};
inline auto const on_not = [](auto& ctx) {
  auto& builder = _val(ctx);
  builder.spill_first();
  const auto& tracker = x3::get<x3::error_handler_tag>(ctx).get();
  builder.ops.push_back(
      ExprBuilder::Pending{Op::not_, precedence(Op::not_),
                           static_cast<std::uint32_t>(&*x3::_where(ctx).begin() - tracker.base)});
};
inline auto const finish_expr = [](auto& ctx) {
  _attr(ctx).finish_into(arena_of(ctx), _val(ctx));
  check_depth(ctx, _val(ctx));
};

// -3 is the number -3; -X is the expression neg(X). The sign was noted in _val.negated.
inline auto const set_sign = [](auto& ctx) { _val(ctx).negated = _attr(ctx) == '-'; };
inline auto const apply_sign = [](auto& ctx) {
  ast::Node& operand = _attr(ctx);
  if (!_val(ctx).negated) {
    _val(ctx) = operand;
    return;
  }
  if (operand.kind == ast::NodeKind::number) {
    operand.number = -operand.number;
    _val(ctx) = operand;
    return;
  }
  ast::Node node;
  node.kind = ast::NodeKind::unary;
  node.op = Op::neg;
  raise_depth(node, operand);
  check_depth(ctx, node);
  append(arena_of(ctx), node.args, operand);
  _val(ctx) = node;
};

inline auto const make_number = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::number;
  _val(ctx).number = _attr(ctx);
};

inline auto const make_string = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::string;
  _val(ctx).text = _attr(ctx);
};

inline auto const set_negated = [](auto& ctx) { _val(ctx).negated = true; };
inline auto const set_functor = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::literal;
  _val(ctx).text = _attr(ctx);
};
inline auto const set_var = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::var;
  _val(ctx).text = _attr(ctx);
};
// ns::b, NS::b: what was read as the functor (or variable) is the namespace.
inline auto const functor_to_ns = [](auto& ctx) {
  _val(ctx).ns_var = _val(ctx).kind == ast::NodeKind::var;
  _val(ctx).ns = _val(ctx).text;
  _val(ctx).has_ns = true;
};
// ::X: a variable only after the `::` of the module's namespace.
inline auto const after_abstract_ns =
    x3::eps[([](auto& ctx) { x3::_pass(ctx) = _val(ctx).has_ns; })];
inline auto const push_item = [](auto& ctx) { append(arena_of(ctx), _val(ctx), _attr(ctx)); };
inline auto const set_args = [](auto& ctx) {
  for (const ast::Node& arg : _attr(ctx)) raise_depth(_val(ctx), arg);
  check_depth(ctx, _val(ctx));
  _val(ctx).args = _attr(ctx);
};

// Moves a parsed list node's items (and tail) into the annotations of the literal.
inline void take_annots(ast::Node& target, ast::Node& list) {
  target.has_annots = true;
  for (const ast::Node& item : list.args) raise_depth(target, item);
  target.has_annot_tail = list.has_tail;
  target.annots = list.args;
}
inline auto const set_annots = [](auto& ctx) { take_annots(_val(ctx), _attr(ctx)); };
inline auto const make_unnamed_label = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::literal;
  take_annots(_val(ctx), _attr(ctx));
};

inline auto const set_list = [](auto& ctx) { _val(ctx).kind = ast::NodeKind::list; };
inline auto const push_arg = [](auto& ctx) {
  raise_depth(_val(ctx), _attr(ctx));
  check_depth(ctx, _val(ctx));
  append(arena_of(ctx), _val(ctx).args, _attr(ctx));
};
inline auto const set_tail = [](auto& ctx) {
  raise_depth(_val(ctx), _attr(ctx));
  check_depth(ctx, _val(ctx));
  _val(ctx).has_tail = true;
  append(arena_of(ctx), _val(ctx).args, _attr(ctx));
};

// The text between the braces, without surrounding blanks.
inline std::string_view inner_text(const char* first, const char* last) {
  ++first;
  --last;
  while (first < last && std::isspace(static_cast<unsigned char>(*first))) ++first;
  while (last > first && std::isspace(static_cast<unsigned char>(last[-1]))) --last;
  return std::string_view(first, static_cast<std::size_t>(last - first));
}
inline auto const make_plan_term = [](auto& ctx) {
  const auto& range = _attr(ctx);
  _val(ctx).kind = ast::NodeKind::plan_term;
  _val(ctx).text = inner_text(&*range.begin(), &*range.begin() + range.size());
};
inline auto const set_rule_term = [](auto& ctx) {
  _val(ctx).kind = ast::NodeKind::literal;
  _val(ctx).text = ":-";
};
inline auto const make_body_term = [](auto& ctx) {
  const auto& range = _attr(ctx);
  _val(ctx).kind = ast::NodeKind::body_term;
  _val(ctx).text = inner_text(&*range.begin(), &*range.begin() + range.size());
};

// ---- Bodies ----
inline auto const set_step_kind = [](auto& ctx) { _val(ctx).kind = _attr(ctx); };
inline auto const set_step_term = [](auto& ctx) { _val(ctx).term = _attr(ctx); };
inline auto make_step(StepKind kind) {
  return [kind](auto& ctx) {
    _val(ctx).kind = kind;
    _val(ctx).term = _attr(ctx);
  };
}
inline auto set_kind(StepKind kind) {
  return [kind](auto& ctx) { _val(ctx).kind = kind; };
}
inline auto const make_group = [](auto& ctx) {
  _val(ctx).group = true;
  append(arena_of(ctx), _val(ctx).branches, ast::Branch{ast::Node{}, _attr(ctx)});
};
// A |&| B |&| C (or |||): one fork step whose branches are the operands; a group
// operand `( ... )` contributes its steps as the branch body. The first operand was
// parsed into the fork's place; the second one turns it into a fork.
inline void add_branch(Arena& arena, ast::Step& fork, const ast::Step& item) {
  ast::Branch branch;
  if (item.group) {
    branch.body = item.branches.front().body;
  } else {
    append(arena, branch.body, item);
  }
  append(arena, fork.branches, branch);
}
inline auto add_fork_branch(StepKind kind) {
  return [kind](auto& ctx) {
    Arena& arena = arena_of(ctx);
    ast::Step& fork = _val(ctx);
    if (fork.kind != kind) {  // operands are never forks of the same kind themselves
      const ast::Step first = fork;
      fork = ast::Step{};
      fork.kind = kind;
      fork.id_first = first.id_first;  // the fork starts where its first operand does
      add_branch(arena, fork, first);
    }
    fork.id_last = _attr(ctx).id_last;
    add_branch(arena, fork, _attr(ctx));
  };
}
inline auto const push_step = [](auto& ctx) { append(arena_of(ctx), _val(ctx), _attr(ctx)); };
inline auto const set_condition = [](auto& ctx) { _val(ctx).condition = _attr(ctx); };
inline auto const set_branch_body = [](auto& ctx) { _val(ctx).body = _attr(ctx); };
inline auto const push_branch = [](auto& ctx) {
  append(arena_of(ctx), _val(ctx).branches, _attr(ctx));
};
inline auto const set_else = [](auto& ctx) {
  _val(ctx).has_else = true;
  _val(ctx).else_body = _attr(ctx);
};

// ---- Plans and agent components ----
inline auto const set_trigger_op = [](auto& ctx) { _val(ctx).op = _attr(ctx); };
inline auto const set_trigger_type = [](auto& ctx) { _val(ctx).type = _attr(ctx); };
inline auto const set_trigger_literal = [](auto& ctx) {
  _val(ctx).literal = std::move(_attr(ctx));
};
inline auto const set_label = [](auto& ctx) { _val(ctx).label = std::move(_attr(ctx)); };
inline auto const set_trigger = [](auto& ctx) { _val(ctx).trigger = std::move(_attr(ctx)); };
inline auto const set_context = [](auto& ctx) { _val(ctx).context = std::move(_attr(ctx)); };
inline auto const set_body = [](auto& ctx) { _val(ctx).body = std::move(_attr(ctx)); };
inline auto const set_goal_condition = [](auto& ctx) {
  _val(ctx).goal_condition = std::move(_attr(ctx));
};
inline auto const push_subplan = [](auto& ctx) {
  _val(ctx).subplans.push_back(std::move(_attr(ctx)));
};
inline auto const set_goal = [](auto& ctx) { _val(ctx).literal = std::move(_attr(ctx)); };
inline auto const set_directive = [](auto& ctx) { _val(ctx).literal = std::move(_attr(ctx)); };
inline auto const set_begin = [](auto& ctx) { _val(ctx).block = 'b'; };
inline auto const set_end = [](auto& ctx) {
  _val(ctx).block = 'e';
  _val(ctx).literal.kind = ast::NodeKind::literal;
  _val(ctx).literal.text = "end";
};
inline auto const push_component = [](auto& ctx) {
  const auto& tracker = x3::get<x3::error_handler_tag>(ctx).get();
  if (tracker.sink) {
    (*tracker.sink)(ast::Component(std::move(_attr(ctx))));
    tracker.arena->reset();
    return;
  }
  _val(ctx).components.emplace_back(std::move(_attr(ctx)));
};

}  // namespace teamd::syntax::parser::actions
