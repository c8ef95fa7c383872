// Namespaces of literals (Jason's modules): `ns::b(X)` is a literal whose functor atom is
// "ns::b"; `NS::b(X)` and `ns::X`, with a variable part, are the structure "::"(NS, b(X)).
#pragma once

#include <vector>

#include "terms/term.h"

namespace teamd {

// "::"(NS, L): a namespace or a literal still unknown (a variable).
inline bool is_ns_term(const Term& t) noexcept {
  return t.is_structure() && t.functor() == atoms::ns_functor && t.arity() == 2;
}

// The namespace atom of a literal (atom `default` when it has none).
Term literal_namespace(const Term& literal);
// The literal in namespace `ns` (an atom; `default` removes the namespace). A term that
// is not a literal is returned as it is.
Term in_namespace(const Term& ns, const Term& literal);
// "::"(NS, L) with NS an atom and L a literal as the qualified literal; other terms as
// they are.
Term normalise_ns_term(const Term& t);

// The order a java.util.HashMap (or ConcurrentHashMap) of atoms iterates keys inserted
// in `keys`' order: by bucket of Atom.hashCode (its name's String.hashCode plus that of
// its namespace, `default`), the table doubling from 16 when three-quarters full; in
// insertion order within a bucket. Jason lists namespaces and their properties so.
std::vector<AtomId> java_hash_order(const std::vector<AtomId>& keys);

}  // namespace teamd
