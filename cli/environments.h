// Which C++ environments the command installs: the NXT bridge's (agents bound to robots by
// their .mas2j options, or in-process fake NXTs with --fake-nxt), composed with the
// project's own `environment:` when the command knows it.
#pragma once

#include <cstdint>
#include <string>

namespace teamd {

class Runtime;
struct MasProject;
namespace nxt {
class NxtEnvironment;
}

struct EnvironmentOptions {
  bool fake_nxt = false;   // --fake-nxt: every bound robot is an in-process fake NXT
  std::uint64_t seed = 1;  // --seed: the fake NXTs' worlds and the sessions' jitter
  std::string svg_path;    // --svg FILE: the fake arena with every robot's track, at the end
  std::string arena_path;  // --arena FILE: the fake NXTs' table
};

// Registers the environments the command knows and, when an agent of `project` has an
// `nxt` option, installs the NXT bridge's. Returns false (after printing why to stderr)
// when the project's robot bindings are wrong. `installed`, when given, is set to the NXT
// bridge installed (owned by the runtime), or null.
bool install_environments(Runtime& runtime, const MasProject& project,
                          const EnvironmentOptions& options,
                          nxt::NxtEnvironment** installed = nullptr);

}  // namespace teamd
