// Variable bindings of one intended means or query: numbered slots plus a trail, so that
// a clause is "renamed" by allocating fresh slots at an offset (structure sharing: a
// term's variable i lives in slot offset+i) and undone by popping the trail to a mark.
// Not thread-safe: owned by one agent.
#pragma once

#include <boost/container/small_vector.hpp>
#include <cstdint>

#include "terms/term.h"

namespace teamd {

class Bindings {
 public:
  struct Mark {
    std::uint32_t trail = 0;
    std::uint32_t slots = 0;
  };

  // Adds `count` unbound slots and returns the offset of the first.
  std::uint32_t allocate(std::uint32_t count);
  std::uint32_t size() const { return static_cast<std::uint32_t>(slots_.size()); }

  Mark mark() const {
    return {static_cast<std::uint32_t>(trail_.size()), static_cast<std::uint32_t>(slots_.size())};
  }
  // Unbinds everything bound since `m` and drops the slots allocated since.
  void undo(Mark m);
  // Forgets the trail (bindings stay): call when no mark is outstanding.
  void clear_trail() { trail_.clear(); }

  bool is_bound(std::uint32_t slot) const { return slots_[slot].bound; }
  void bind(std::uint32_t slot, const Term& value, std::uint32_t offset) {
    Slot& s = slots_[slot];
    s.value = value;
    s.offset = offset;
    s.bound = true;
    trail_.push_back(slot);
  }

  // Follows bound variables. The returned pointer is valid until the next allocate().
  struct Deref {
    const Term* term;
    std::uint32_t offset;
  };
  Deref deref(const Term& t, std::uint32_t offset) const {
    const Term* term = &t;
    while (term->is_var()) {
      const std::uint32_t slot = offset + term->var_index();
      if (slot >= slots_.size() || !slots_[slot].bound) break;
      offset = slots_[slot].offset;
      term = &slots_[slot].value;
    }
    return {term, offset};
  }
  // What a bound slot holds, one step (not followed): Jason's unifier as .intention lists it.
  Deref bound_value(std::uint32_t slot) const { return {&slots_[slot].value, slots_[slot].offset}; }

 private:
  struct Slot {
    Term value;
    std::uint32_t offset = 0;
    bool bound = false;
  };
  // Inline while small: most plans, queries and belief look-ups need a few slots, so a
  // fresh Bindings allocates nothing (5 allocations a hop of the token ring before).
  boost::container::small_vector<Slot, 6> slots_;
  boost::container::small_vector<std::uint32_t, 8> trail_;
};

// Resolves `t` (in slots at `offset`) into a standalone term: bound variables replaced by
// their values, ground arithmetic evaluated (as Jason's capply), and the remaining free
// variables renumbered 0..n-1 in order of appearance. `free_count` receives n.
Term resolve(const Term& t, std::uint32_t offset, const Bindings& env,
             std::uint32_t* free_count = nullptr);

// Resolves a literal as `resolve` does but gives the result the annotations `annots`
// (one renaming for all arguments, so distinct free variables stay distinct).
Term resolve_with_annots(const Term& literal, std::uint32_t offset, const Bindings& env,
                         const Term& annots);

// Like resolve, but keeps expressions unevaluated (used for plans and formulas as data).
Term resolve_keep_exprs(const Term& t, std::uint32_t offset, const Bindings& env,
                        std::uint32_t* free_count = nullptr);

// Number of variable slots a standalone term needs (highest var index + 1).
std::uint32_t var_span(const Term& t);

}  // namespace teamd

namespace teamd {
// Like resolve, but a free variable in slot s becomes Var(s): the result is a term to be
// used at offset 0 in the same Bindings, still linked to the original variables.
Term instantiate(const Term& t, std::uint32_t offset, const Bindings& env);
}  // namespace teamd
