// Start-up for running a MAS from the command line (the options: cli/command_line.cpp).
#include "run.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "cli/inspect.h"
#include "cli/library_path.h"
#include "cli/run_stats.h"
#include "cli/watchdog.h"
#include "syntax/parse.h"
#include "teamwork_actions.h"

namespace teamd {
namespace {

void print_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Diagnostic::Severity::error)
      std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

}  // namespace

int run_mas(RunOptions run) {
  RunOptions* options = &run;
  std::optional<RunStats> stats;  // from the start: loading counts towards the peaks
  if (options->stats) stats.emplace();
  if (options->max_memory_mib == 0) options->max_memory_mib = default_max_memory_mib();
  // A closed stdout (`teamd ... | head -1`) is a write error the runtime reports, not death
  // by SIGPIPE (status 141, no message, robots not halted).
  std::signal(SIGPIPE, SIG_IGN);
  if (!options->environments.svg_path.empty()) {
    // Checked before the MAS runs: an unwritable --svg file was found only at the end.
    std::FILE* svg = std::fopen(options->environments.svg_path.c_str(), "a");
    if (!svg) {
      std::fprintf(stderr, "teamd: --svg: cannot write %s: %s\n",
                   options->environments.svg_path.c_str(), std::strerror(errno));
      return 2;
    }
    std::fclose(svg);
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // agents' lines show as they happen, also in pipes
  spdlog::set_default_logger(spdlog::stderr_color_mt("teamd"));
  options->runtime.library_paths = library_paths();
  std::optional<HostPlan>
      host_plan;  // a host of a distributed MAS: its transport outlives the runtime
  Runtime runtime(options->runtime);
  Watchdog watchdog(options->runtime.max_time_s, options->max_memory_mib);  // gone before runtime
  register_teamwork_actions(runtime.internal_actions());
  nxt::NxtEnvironment* robots = nullptr;  // the NXT bridge, when the project has robots
  const std::filesystem::path path(options->file);
  if (path.extension() == ".asl") {
    ParseOptions parse_options;
    parse_options.library_paths = options->runtime.library_paths;
    parse_options.warn_singletons = false;
    auto program = parse_agent_file(options->file, parse_options);
    if (!program.ok()) {
      print_errors(program.diagnostics);
      return 2;
    }
    auto added =
        runtime.add_agent(path.stem().string(), *program.value, "file:" + path.filename().string());
    if (!added) {
      std::fprintf(stderr, "teamd: %s\n", added.error().message.c_str());
      return 2;
    }
  } else {
    auto project = parse_mas2j_file(options->file);
    if (!project.ok()) {
      print_errors(project.diagnostics);
      return 2;
    }
    for (const Diagnostic& d : project.diagnostics)  // options teamd does not honour
      if (d.severity == Diagnostic::Severity::warning)
        std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
    if (is_distributed(*project.value, options->distributed)) {
      auto plan = plan_host(*project.value, options->distributed);
      if (!plan) {
        std::fprintf(stderr, "teamd: %s\n", plan.error().message.c_str());
        return 2;
      }
      host_plan.emplace(std::move(*plan));
      *project.value = host_plan->part;  // this host's agents only (and robots)
    }
    if (!install_environments(runtime, *project.value, options->environments)) return 2;
    if (!install_environments(runtime, *project.value, options->environments, &robots)) return 2;
    if (auto loaded = runtime.load(*project.value); !loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
      return 2;
    }
    if (host_plan) {
      if (auto joined = join_hosts(runtime, *host_plan, options->runtime.max_time_s); !joined) {
        std::fprintf(stderr, "teamd: %s\n", joined.error().message.c_str());
        return 2;
      }
    }
  }
  bool inspector_failed = false;  // destroyed before the runtime, after run() returns
  auto inspector = start_inspector(runtime, *options, robots, inspector_failed);
  if (inspector_failed) return 2;
  watchdog.running(runtime);
  const int status = runtime.run();
  if (host_plan) host_plan->transport->stop(status);  // the others hear how this host ended
  if (inspector) inspector->finish(status);           // the pages show how it ended
  inspector.reset();
  if (const MessageFaults* faults = runtime.message_faults()) {
    const auto c = faults->counts();
    std::fprintf(
        stderr,
        "teamd: message faults (%s): %llu messages, %llu delayed, %llu overtaken, %llu duplicated, "
        "%llu dropped\n",
        describe(faults->options()).c_str(), static_cast<unsigned long long>(c.messages),
        static_cast<unsigned long long>(c.delayed), static_cast<unsigned long long>(c.reordered),
        static_cast<unsigned long long>(c.duplicated), static_cast<unsigned long long>(c.dropped));
  }
  if (stats) stats->print(runtime, stderr);
  return status;
}

}  // namespace teamd
