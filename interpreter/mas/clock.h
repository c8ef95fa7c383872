// Forwarding header: Clock now lives in util/clock.h, below agent/ and the NXT bridge's
// link layer that use it. Kept so that branches still including "mas/clock.h" merge.
#pragma once

#include <teamd/clock.h>
