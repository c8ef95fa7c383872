// The syntax tree of `.asl` and `.mas2j` text as the X3 grammars build it, before
// lowering to runtime terms and plans. Every node is position-tagged with byte offsets.
// Terms live in an Arena and view their text in the source: valid while both are.
#pragma once

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "program/plan.h"
#include "terms/term.h"

namespace teamd::syntax::ast {

namespace x3 = boost::spirit::x3;

// position_tagged's id_first/id_last hold the node's byte offsets [first, last) in the
// parsed text (our SourceTracker stores offsets directly instead of an iterator table).
inline std::uint32_t offset_of(const x3::position_tagged& node) {
  return node.id_first < 0 ? 0 : static_cast<std::uint32_t>(node.id_first);
}

enum class NodeKind : std::uint8_t {
  number,     // number
  string,     // text: the unescaped value
  var,        // text: name; annots when written X[...] (rejected by lowering)
  literal,    // text: functor (dotted, or quoted with its quotes); args; annots
  list,       // args: items; tail when has_tail
  plan_term,  // text: source between the braces of {+!g <- ...} (a plan or trigger)
  body_term,  // text: source between the braces of { !a; !b } (a plan body)
  unary,      // op: neg, not_ (unary plus is dropped); args[0]
  binary,     // op; args[0], args[1]
};

// Children of a node and steps of a body, linked in source order through their `next`
// member. The items live in the parse's Arena, so a list is three words and copying a
// node never copies its subtree.
template <class T>
struct ArenaList {
  T* first = nullptr;
  T* last = nullptr;
  std::uint32_t count = 0;

  struct iterator {
    const T* item;
    const T& operator*() const { return *item; }
    const T* operator->() const { return item; }
    iterator& operator++() {
      item = item->next;
      return *this;
    }
    bool operator!=(const iterator& other) const { return item != other.item; }
  };
  std::uint32_t size() const { return count; }
  bool empty() const { return count == 0; }
  const T& front() const { return *first; }
  const T& back() const { return *last; }
  iterator begin() const { return {first}; }
  iterator end() const { return {nullptr}; }
  void push_back(T* item) {
    item->next = nullptr;
    if (last) {
      last->next = item;
    } else {
      first = item;
    }
    last = item;
    ++count;
  }
};

struct Node;
using NodeList = ArenaList<Node>;

// One term or expression. A single node type keeps X3's attribute handling simple, and
// plain data (text views into the source or the arena, children in the arena) makes
// moving a node a copy of a few words and destroying it free.
//
// The nodes here have a user-provided default constructor: X3 value-initialises
// attributes (`T attr{}`), which for an implicit constructor zeroes the whole object
// before the member initialisers run again, once per rule and action.
struct Node : x3::position_tagged {
  Node() {}
  NodeKind kind = NodeKind::number;
  Op op = Op::add;
  bool negated = false;         // literal: strong negation ~
  bool has_annots = false;      // literal/var: an annotation list was written
  bool has_tail = false;        // list: the last element of args is the tail after '|'
  bool has_annot_tail = false;  // literal/var: the last of annots is the tail after '|'
  bool has_ns = false;          // literal/var: written ns::b, NS::b or ::b (ns empty)
  bool ns_var = false;          // the namespace is a variable (NS::b)
  std::uint32_t depth = 0;      // height of the tree below (0 for a leaf), bounded while parsing
  double number = 0;
  std::string_view text;
  std::string_view ns;  // the namespace written before '::' (empty for ::b)
  NodeList args;
  NodeList annots;       // annotation items (the last is the tail when has_annot_tail)
  Node* next = nullptr;  // the following node of the NodeList this node is in
};

struct Step;
using Body = ArenaList<Step>;

// A guarded body: if/elif/while/for condition, or a fork branch (no condition).
struct Branch {
  Node condition;
  Body body;
  Branch* next = nullptr;
};

// One body formula. `group` marks a parenthesised body `( !a; !b )` (as a fork branch);
// plain formulas get their final kind (action, internal action, constraint) in lowering.
struct Step : x3::position_tagged {
  Step() {}
  StepKind kind = StepKind::action;
  bool group = false;
  bool has_else = false;
  Node term;
  ArenaList<Branch> branches;
  Body else_body;
  Step* next = nullptr;
};

struct Trigger : x3::position_tagged {
  Trigger() {}
  char op = '+';    // '+' or '-'
  char type = ' ';  // ' ' belief, '!' achieve, '?' test
  Node literal;
};

struct Plan : x3::position_tagged {
  Plan() {}
  boost::optional<Node> label;
  Trigger trigger;
  boost::optional<Node> context;
  boost::optional<Node> goal_condition;  // `<: C` (Jason 3's goal condition)
  Body body;
  std::vector<Plan> subplans;  // `{ plans }` after the plan's '.' (Jason 3's sub-plans)
  std::uint32_t code_at = 0;   // offset of the token after the trigger
};

struct Clause : x3::position_tagged {
  Node head;
  boost::optional<Node> body;
};

struct Goal : x3::position_tagged {
  Node literal;
};

struct Directive : x3::position_tagged {
  Node literal;
  char block = ' ';  // 'b' for { begin d }, 'e' for { end }
};

using Component = std::variant<Clause, Goal, Plan, Directive>;

struct Agent {
  std::vector<Component> components;
};

// .mas2j ---------------------------------------------------------------------------

struct MasOption {
  std::string key;
  Node value;
};

struct MasAgent : x3::position_tagged {
  std::string name;
  boost::optional<std::string> file;
  std::vector<MasOption> options;   // [key=value, ...]
  std::vector<MasOption> settings;  // agentArchClass, agentClass, beliefBaseClass, at
  int instances = 1;
  bool numbered = false;
};

struct MasSection : x3::position_tagged {
  std::string key;  // infrastructure, environment, executionControl, classpath, aslSourcePath
  Node value;       // the class term, or a list of strings for the path sections
};

struct Mas : x3::position_tagged {
  std::string name;
  std::vector<MasSection> sections;
  std::vector<MasAgent> agents;
};

}  // namespace teamd::syntax::ast
