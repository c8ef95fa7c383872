// The interpreter's view of atoms: the public one (<teamd/atom.h>: ids, interning,
// namespaces) and the test for names of internal actions and library functions.
#pragma once

#include <teamd/atom.h>

namespace teamd {

// True when the atom names an internal action or a library function:
// it starts with '.' or holds a '.' (as `.print`, `math.abs`, `lib.act`).
bool is_internal_action_name(AtomId id);

}  // namespace teamd
