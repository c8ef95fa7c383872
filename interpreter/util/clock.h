// Forwarding header: Clock is public API, <teamd/clock.h>.
#pragma once

#include <teamd/clock.h>
