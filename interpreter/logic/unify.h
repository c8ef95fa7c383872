// Unification of two terms in one Bindings, with Jason's annotation rule: the first
// term's annotations must be a subset of the second's. No occurs check, as Jason.
#pragma once

#include "logic/bindings.h"

namespace teamd {

// Unifies `pattern` (slots at pattern_offset) with `target` (slots at target_offset).
// On failure the bindings made by this call are undone.
bool unify(const Term& pattern, std::uint32_t pattern_offset, const Term& target,
           std::uint32_t target_offset, Bindings& env);

// Unification ignoring annotations entirely (belief base matching of the literal part).
bool unify_no_annots(const Term& pattern, std::uint32_t pattern_offset, const Term& target,
                     std::uint32_t target_offset, Bindings& env);

// Structural equality of two terms under the bindings (Jason's `==`).
bool equal_under(const Term& a, std::uint32_t a_offset, const Term& b, std::uint32_t b_offset,
                 const Bindings& env);

}  // namespace teamd
