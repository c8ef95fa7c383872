// Terms, the values agents reason about (atoms, numbers, strings, structures, lists), and
// their Jason-style printing (to_string): what percepts, actions and messages are made of.
#pragma once

// Transitional: Term's definition moves here from interpreter/terms/ in the last commit of
// the seams work (two branches edit terms/term.h this session).
#include "terms/term.h"
#include "terms/term_print.h"
