// Forwarding header: the environment interface is public API, <teamd/environment.h>.
#pragma once

#include <teamd/environment.h>
