// Jason 3's standard order of terms (Term.compareTo), as .sort, .min/.max, .setof and the
// set operations see it: numbers < strings < lists < atoms and structures < variables
// (named before unnamed). Literals compare by functor, then negation (positive first),
// then arguments pairwise, then arity, then annotations; lists element by element.
// See notes/jason-semantics.md §1. Pure functions, thread-safe.
#pragma once

#include <vector>

#include "terms/term.h"

namespace teamd::stdlib {

// Negative, zero or positive as `a` sorts before, with or after `b` (standalone terms).
int jason_compare(const Term& a, const Term& b);

// Java's Collections.sort: a stable sort by jason_compare.
void jason_sort(std::vector<Term>& items);

// A TreeSet built by adding `items` in turn: sorted, first of each equal run kept.
std::vector<Term> jason_set(const std::vector<Term>& items);

// Pred.addAnnot: `annot` inserted into the sorted annotation list, unless an equal one is
// already there.
Term jason_add_annot(const Term& annots, const Term& annot);

}  // namespace teamd::stdlib
