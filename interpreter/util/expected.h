// Forwarding header: Expected is public API, <teamd/expected.h>.
#pragma once

#include <teamd/expected.h>
