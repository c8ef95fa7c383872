// Draws a fake NXT's world as SVG: the arena, obstacles, sheets (faded once removed), the
// robot's true track and where it believes it is. For people, after a run (--svg FILE).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fake/world.h"

namespace teamd::nxt {

std::string render_svg(const World& world, const std::string& title);

// Several robots on one table (teamd --fake-nxt --svg): the first world's arena and sheets
// (a sheet is faded when any robot's world removed it), each robot's true track in its own
// colour with its name at the end of the track.
std::string render_team_svg(const std::vector<std::pair<std::string, World>>& robots,
                            const std::string& title);

}  // namespace teamd::nxt
