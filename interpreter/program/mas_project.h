// Forwarding header: MasProject is public API, <teamd/project.h>.
#pragma once

#include <teamd/project.h>

#include "program/source_pos.h"
#include "terms/term.h"
