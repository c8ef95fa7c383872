// Draws a fake NXT's world as SVG: the arena, obstacles, sheets (faded once removed), the
// robot's true track and where it believes it is. For people, after a run (--svg FILE).
#pragma once

#include <string>

#include "fake/world.h"

namespace teamd::nxt {

std::string render_svg(const World& world, const std::string& title);

}  // namespace teamd::nxt
