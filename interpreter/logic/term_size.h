// The walk size of a term with its bindings followed (Term::size() of what resolve() would
// build), counted without building it: what the term-size budget checks before a step.
#pragma once

#include <cstdint>

#include "logic/bindings.h"

namespace teamd {

// Nodes a walk of `t` (slots at `offset`) would visit; a part already plain (ground, no
// expression) counts its stored size without being entered. Counting stops once past
// `limit` (the result is then some value above it). O(the unbound and non-plain parts).
std::uint64_t bound_size(const Term& t, std::uint32_t offset, const Bindings& env,
                         std::uint64_t limit);

}  // namespace teamd
