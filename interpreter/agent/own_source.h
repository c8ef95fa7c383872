// source(self): what an agent's own beliefs, rules and goals carry (agent.cpp), for the
// cycle and for actions that add them (.include).
#pragma once

#include "terms/term.h"

namespace teamd {

// source(self), and a literal with it added unless it names a source already.
Term source_self();
Term with_source_self(const Term& literal);

}  // namespace teamd
