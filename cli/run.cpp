// Option parsing and start-up for running a MAS from the command line.
#include "run.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/environments.h"
#include "cli/library_path.h"
#include "cli/watchdog.h"
#include "mas/runtime.h"
#include "syntax/parse.h"
#include "teamwork_actions.h"

namespace teamd {
namespace {

struct Options {
  std::string file;
  RuntimeOptions runtime;
  EnvironmentOptions environments;
  std::size_t max_memory_mib = default_max_memory_mib();
};

constexpr const char* kUsage =
    "usage: teamd FILE.mas2j|FILE.asl [--threads N] [--speed X] [--log-level LEVEL]\n"
    "             [--max-time SECONDS] [--fake-nxt] [--seed N] [--svg FILE] [--arena FILE]\n"
    "             [--message-faults delay=MIN-MAX,reorder=P,dup=P,drop=P,seed=N]\n"
    "             [--max-agents N] [--max-memory MIB]\n"
    "       teamd check FILE.asl|FILE.mas2j ...\n"
    "       teamd test FILE.asl|DIR ... [--timeout MS] [--junit FILE]\n";

std::optional<double> number(const std::string& text) {
  double value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<Options> parse_options(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "teamd: %s needs a value\n", a.c_str());
        return std::nullopt;
      }
      return args[++i];
    };
    if (a == "--threads" || a == "--speed" || a == "--max-time") {
      auto v = value();
      if (!v) return std::nullopt;
      auto n = number(*v);
      if (!n || *n < 0) {
        std::fprintf(stderr, "teamd: %s needs a non-negative number, got '%s'\n", a.c_str(), v->c_str());
        return std::nullopt;
      }
      if (a == "--threads") o.runtime.threads = static_cast<unsigned>(*n);
      if (a == "--speed") o.runtime.speed = *n > 0 ? *n : 1;
      if (a == "--max-time") o.runtime.max_time_s = *n;
    } else if (a == "--max-agents" || a == "--max-memory") {
      auto v = value();
      if (!v) return std::nullopt;
      auto n = number(*v);
      if (!n || *n < 1 || *n > 1e12 || *n != static_cast<double>(static_cast<std::size_t>(*n))) {
        std::fprintf(stderr, "teamd: %s needs a positive integer, got '%s'\n", a.c_str(), v->c_str());
        return std::nullopt;
      }
      (a == "--max-agents" ? o.runtime.max_agents : o.max_memory_mib) = static_cast<std::size_t>(*n);
    } else if (a == "--log-level") {
      auto v = value();
      if (!v) return std::nullopt;
      spdlog::set_level(spdlog::level::from_str(*v));
    } else if (a == "--fake-nxt") {
      o.environments.fake_nxt = true;
    } else if (a == "--seed") {
      auto v = value();
      if (!v) return std::nullopt;
      std::uint64_t seed = 0;
      auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), seed);
      if (ec != std::errc() || ptr != v->data() + v->size()) {
        std::fprintf(stderr, "teamd: --seed needs a non-negative integer, got '%s'\n", v->c_str());
        return std::nullopt;
      }
      o.environments.seed = seed;
    } else if (a == "--message-faults") {
      auto v = value();
      if (!v) return std::nullopt;
      auto faults = parse_message_faults(*v);
      if (!faults) {
        std::fprintf(stderr, "teamd: %s\n", faults.error().message.c_str());
        return std::nullopt;
      }
      o.runtime.message_faults = *faults;
    } else if (a == "--svg" || a == "--arena") {
      auto v = value();
      if (!v) return std::nullopt;
      (a == "--svg" ? o.environments.svg_path : o.environments.arena_path) = *v;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "teamd: unknown option %s\n%s", a.c_str(), kUsage);
      return std::nullopt;
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      std::fprintf(stderr, "teamd: only one project file may be given (%s)\n", a.c_str());
      return std::nullopt;
    }
  }
  if (o.file.empty()) {
    std::fputs(kUsage, stderr);
    return std::nullopt;
  }
  return o;
}

void print_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Diagnostic::Severity::error) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

}  // namespace

int run_mas(const std::vector<std::string>& args) {
  auto options = parse_options(args);
  if (!options) return 2;
  // A closed stdout (`teamd ... | head -1`) is a write error the runtime reports, not death
  // by SIGPIPE (status 141, no message, robots not halted).
  std::signal(SIGPIPE, SIG_IGN);
  if (!options->environments.svg_path.empty()) {
    // Checked before the MAS runs: an unwritable --svg file was found only at the end.
    std::FILE* svg = std::fopen(options->environments.svg_path.c_str(), "a");
    if (!svg) {
      std::fprintf(stderr, "teamd: --svg: cannot write %s: %s\n", options->environments.svg_path.c_str(),
                   std::strerror(errno));
      return 2;
    }
    std::fclose(svg);
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // agents' lines show as they happen, also in pipes
  spdlog::set_default_logger(spdlog::stderr_color_mt("teamd"));
  options->runtime.library_paths = library_paths();
  Runtime runtime(options->runtime);
  Watchdog watchdog(options->runtime.max_time_s, options->max_memory_mib);  // gone before runtime
  register_teamwork_actions(runtime.internal_actions());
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
    auto added = runtime.add_agent(path.stem().string(), *program.value, "file:" + path.filename().string());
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
      if (d.severity == Diagnostic::Severity::warning) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
    if (!install_environments(runtime, *project.value, options->environments)) return 2;
    if (auto loaded = runtime.load(*project.value); !loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
      return 2;
    }
  }
  watchdog.running(runtime);
  const int status = runtime.run();
  if (const MessageFaults* faults = runtime.message_faults()) {
    const auto c = faults->counts();
    std::fprintf(stderr, "teamd: message faults (%s): %llu messages, %llu delayed, %llu overtaken, %llu duplicated, %llu dropped\n",
                 describe(faults->options()).c_str(), static_cast<unsigned long long>(c.messages),
                 static_cast<unsigned long long>(c.delayed), static_cast<unsigned long long>(c.reordered),
                 static_cast<unsigned long long>(c.duplicated), static_cast<unsigned long long>(c.dropped));
  }
  return status;
}

}  // namespace teamd
