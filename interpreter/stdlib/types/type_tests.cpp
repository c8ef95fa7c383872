// .ground(T) .atom(T) .number(T) .structure(T) .literal(T) .list(T) (Jason's ground.java,
// atom.java ...): one-argument tests of the bound value of T, each true when jason_types()
// of T holds its name. Jason quirk kept: .structure(b) is false for an atom written as an
// argument (Jason's parser makes it an Atom; its own test suite notes the manual says true),
// but true for one written as an operand of a relational operator (`Z = b; .structure(Z)`:
// a LiteralImpl in Jason, Term::literal_atom here).
#include <algorithm>

#include "logic/arith.h"
#include "stdlib/support/ia_support.h"
#include "stdlib/types/types.h"
#include "terms/collection.h"

namespace teamd::stdlib {

std::vector<AtomId> jason_types(const Term& t) {
  const bool arithmetic = is_arithmetic_expr(t);
  const bool atom = t.is_atom() && !t.is_nil();
  const bool literal = atom || t.is_structure() || (t.is_expr() && !arithmetic);
  const bool structure =
      t.is_structure() || t.is_list() || t.is_literal_atom() || (t.is_expr() && !arithmetic);
  std::vector<AtomId> types;
  if (is_numeric(t)) types.push_back(intern("number"));
  if (atom) types.push_back(intern("atom"));
  if (literal) types.push_back(intern("literal"));
  if (t.is_string()) types.push_back(intern("string"));
  if (t.is_list()) types.push_back(intern("list"));
  if (t.is_object() && collection_type_name(t) != "queue")
    types.push_back(intern(collection_type_name(t)));
  if (structure) types.push_back(intern("structure"));
  if (t.is_object() && collection_type_name(t) == "queue") types.push_back(intern("queue"));
  if (t.is_ground()) types.push_back(intern("ground"));
  if (t.is_var()) types.push_back(intern("free"));
  return types;
}

namespace {

void add_test(IaRegistry& registry, std::string_view name) {
  const AtomId type = intern(name);
  std::string dotted =
      ".";  // not `"." + std::string(name)`: gcc 12's -Wrestrict false positive in Release
  dotted += name;
  registry.add(dotted, [name, type](IaCall& call) {
    if (auto error = check_arity(call, name, 1, 1)) return std::move(*error);
    const auto types = jason_types(arg_value(call, 0));
    return truth(std::find(types.begin(), types.end(), type) != types.end());
  });
}

}  // namespace

void register_type_tests(IaRegistry& registry) {
  for (std::string_view name : {"ground", "atom", "number", "structure", "literal", "list"})
    add_test(registry, name);
}

}  // namespace teamd::stdlib
