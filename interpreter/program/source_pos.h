// Forwarding header: SourcePos is public API, <teamd/source_pos.h>.
#pragma once

#include <teamd/source_pos.h>

#include "terms/atom.h"
