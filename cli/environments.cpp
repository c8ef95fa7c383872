// The command's environments: the NXT bridge's NxtEnvironment when the project binds robots.
#include "cli/environments.h"

#include <cstdio>
#include <map>

#include "mas/runtime.h"

#ifdef TEAMD_HAVE_NXT_BRIDGE
#include "environment/nxt_environment.h"
#endif

namespace teamd {

bool install_environments(Runtime& runtime, const MasProject& project, const EnvironmentOptions& options) {
  // C++ environments by the name a .mas2j gives after `environment:` (none yet).
  std::map<std::string, EnvironmentFactory> factories;
  for (const auto& [name, factory] : factories) runtime.register_environment(name, factory);
#ifdef TEAMD_HAVE_NXT_BRIDGE
  auto bindings = nxt::bindings_from_project(project);
  if (!bindings) {
    std::fprintf(stderr, "teamd: %s\n", bindings.error().message.c_str());
    return false;
  }
  if (bindings->empty()) {
    if (options.fake_nxt) std::fprintf(stderr, "teamd: --fake-nxt: no agent of %s has an nxt option\n", project.file.c_str());
    if (!options.svg_path.empty()) std::fprintf(stderr, "teamd: --svg: no robot to draw\n");
    return true;
  }
  if (options.fake_nxt) {
    for (const auto& b : *bindings) {
      if (!nxt::binding_role(b)) {
        std::fprintf(stderr,
                     "teamd: agent %s: --fake-nxt cannot tell whether robot %s is a rescuer or a doctor; "
                     "add nxt_role=\"rescuer\" or nxt_role=\"doctor\"\n",
                     b.agent.c_str(), b.name.c_str());
        return false;
      }
    }
  } else if (!options.svg_path.empty()) {
    std::fprintf(stderr, "teamd: --svg draws in-process fake NXTs only (use --fake-nxt); ignored\n");
  }
  nxt::NxtEnvironmentOptions o;
  o.fake_nxt = options.fake_nxt;
  o.seed = options.seed;
  o.svg_path = options.fake_nxt ? options.svg_path : "";
  o.arena_path = options.arena_path;
  o.other_environments = factories;
  runtime.set_environment(std::make_unique<nxt::NxtEnvironment>(std::move(o)));
#else
  (void)project;
  if (options.fake_nxt) std::fprintf(stderr, "teamd: --fake-nxt: this teamd was built without the NXT bridge\n");
#endif
  return true;
}

}  // namespace teamd
