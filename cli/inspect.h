// `teamd --inspect`: the web inspector on the run's runtime (inspector/, docs/inspector.md).
#pragma once

#include <memory>

#include "cli/run.h"
#include "inspector_server.h"

namespace teamd {

namespace nxt {
class NxtEnvironment;
}

// Starts the inspector the options ask for (null and nothing done without --inspect), or
// prints why it cannot (a non-loopback address without --inspect-token, a port in use) and
// sets `failed`. `robots`: the NXT bridge when the project has robots, else null.
std::unique_ptr<inspector::InspectorServer> start_inspector(Runtime& runtime,
                                                            const RunOptions& options,
                                                            const nxt::NxtEnvironment* robots,
                                                            bool& failed);

}  // namespace teamd
