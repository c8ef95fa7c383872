// Namespaces of literals (see namespace.h).
#include "terms/namespace.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "terms/annotated_var.h"

namespace teamd {

Term literal_namespace(const Term& literal) {
  return Term::atom(literal.is_literal() ? namespace_of(literal.functor()) : atoms::default_ns);
}

Term in_namespace(const Term& ns, const Term& literal) {
  if (!ns.is_atom() || !literal.is_literal() || is_annotated_var(literal) || is_ns_term(literal))
    return literal;
  const std::string_view name = atom_name(local_name(literal.functor()));
  if (!name.empty() && (name[0] == '.' || name[0] == '$')) return literal;  // actions, plan terms
  const AtomId functor = qualified(ns.atom_id(), literal.functor());
  if (functor == literal.functor()) return literal;
  if (literal.is_atom()) return Term::atom(functor);
  return Term::structure(functor, literal.args(), literal.annots(), literal.negated());
}

Term normalise_ns_term(const Term& t) {
  if (!is_ns_term(t) || !t.arg(0).is_atom()) return t;
  const Term& inner = t.arg(1);
  if (!inner.is_literal() || is_annotated_var(inner) || is_ns_term(inner)) return t;
  return in_namespace(t.arg(0), inner);
}

namespace {

std::int32_t java_string_hash(std::string_view text) {
  std::uint32_t h = 0;
  for (const unsigned char c : text) h = 31 * h + c;  // atoms are ASCII
  return static_cast<std::int32_t>(h);
}

}  // namespace

std::vector<AtomId> java_hash_order(const std::vector<AtomId>& keys) {
  std::size_t capacity = 16;
  while (keys.size() > capacity * 3 / 4) capacity *= 2;
  const auto default_hash = static_cast<std::uint32_t>(java_string_hash("default"));
  auto bucket = [&](AtomId key) {
    std::uint32_t h = default_hash;
    if (key != atoms::default_ns) h += static_cast<std::uint32_t>(java_string_hash(atom_name(key)));
    return (h ^ (h >> 16)) & 0x7fffffffu & (capacity - 1);
  };
  std::vector<AtomId> out = keys;
  std::stable_sort(out.begin(), out.end(),
                   [&](AtomId a, AtomId b) { return bucket(a) < bucket(b); });
  return out;
}

}  // namespace teamd
