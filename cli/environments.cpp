// The command's environments: the NXT bridge's NxtEnvironment when the project binds robots.
#include "cli/environments.h"

#include <teamd/nxt_environment.h>

#include <cstdio>

#include "environment/robot_binding.h"
#include "mas/runtime.h"

namespace teamd {

bool install_environments(Runtime& runtime, const MasProject& project,
                          const EnvironmentOptions& options, nxt::NxtEnvironment** installed) {
  auto bindings = nxt::bindings_from_project(project);
  if (!bindings) {
    std::fprintf(stderr, "teamd: %s\n", bindings.error().message.c_str());
    return false;
  }
  if (bindings->empty()) {
    if (options.fake_nxt)
      std::fprintf(stderr, "teamd: --fake-nxt: no agent of %s has an nxt option\n",
                   project.file.c_str());
    if (!options.svg_path.empty()) std::fprintf(stderr, "teamd: --svg: no robot to draw\n");
    return true;
  }
  if (!options.fake_nxt && !options.svg_path.empty()) {
    std::fprintf(stderr,
                 "teamd: --svg draws in-process fake NXTs only (use --fake-nxt); ignored\n");
  }
  // Whether --fake-nxt can tell each robot's role is the environment's check, at its start.
  nxt::NxtEnvironmentOptions o;
  o.fake_nxt = options.fake_nxt;
  o.seed = options.seed;
  o.svg_path = options.fake_nxt ? options.svg_path : "";
  o.arena_path = options.arena_path;
  auto environment = std::make_unique<nxt::NxtEnvironment>(std::move(o));
  if (installed) *installed = environment.get();
  runtime.set_environment(std::move(environment));
  return true;
}

}  // namespace teamd
