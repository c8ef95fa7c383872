// Atoms and functor names (`lamp`, `ns::b`), interned once, process-wide, and compared by
// id. Thread-safe: intern() takes a lock; atom_name() and the namespace views are lock-free.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace teamd {

using AtomId = std::uint32_t;

// Ids fixed at start-up, so hot paths compare against constants.
namespace atoms {
inline constexpr AtomId nil = 0;  // "[]"
inline constexpr AtomId true_ = 1;
inline constexpr AtomId false_ = 2;
inline constexpr AtomId source = 3;
inline constexpr AtomId self = 4;
inline constexpr AtomId percept = 5;
inline constexpr AtomId anonymous = 6;  // "_"
inline constexpr AtomId url = 7;
inline constexpr AtomId atomic = 8;
inline constexpr AtomId error = 9;
inline constexpr AtomId error_msg = 10;
inline constexpr AtomId code = 11;
inline constexpr AtomId code_src = 12;
inline constexpr AtomId code_line = 13;
inline constexpr AtomId kqml = 14;
inline constexpr AtomId count = 15;
inline constexpr AtomId ns_functor = 18;  // "::", of NS::b with a variable part
inline constexpr AtomId default_ns = 19;  // "default", the namespace of unqualified names
}  // namespace atoms

// Interns `name` and returns its id; the same text always yields the same id.
AtomId intern(std::string_view name);

// The text of an interned atom. The view stays valid for the life of the process.
std::string_view atom_name(AtomId id);

// Namespaces (Jason 2+): `ns::b` is the functor atom "ns::b", so that beliefs, plans and
// unification tell namespaces apart at no cost; the default namespace is the unqualified
// name. These views are lock-free (the parts are interned with the qualified name).
bool has_namespace(AtomId id);
AtomId namespace_of(AtomId id);  // atoms::default_ns when unqualified
AtomId local_name(AtomId id);    // "b" of "ns::b"; the id itself when unqualified
// The functor `functor` (its local name) placed in namespace `ns` (default: unqualified).
AtomId qualified(AtomId ns, AtomId functor);

}  // namespace teamd
