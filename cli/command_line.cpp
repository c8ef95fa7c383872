// The teamd command line on CLI11: one parser for the three subcommands, their options
// declared once (the run's and the test's --speed, the number checks), usage errors in one
// style (`teamd: WHY`, a pointer to --help, status 2).
#include "cli/command_line.h"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/check.h"
#include "cli/library_path.h"
#include "cli/run.h"
#include "cli/test_command.h"
#include "mas/message_faults.h"

#ifndef TEAMD_VERSION
#define TEAMD_VERSION "unknown"
#endif

namespace teamd {
namespace {

constexpr const char* kDescription =
    "teamd runs multi-agent systems written in AgentSpeak (Jason 3.x dialect): a .mas2j project or "
    "one .asl agent, with the teamwork library and the LEGO NXT bridge (or fake NXTs).";

constexpr const char* kFooter =
    "teamd FILE [options] is teamd run FILE [options]. `teamd --help-all` lists every subcommand's "
    "options.\n"
    "Exit status of a run: 0 after .stopMAS (or its ExitValue) or when nothing can happen any "
    "more, 1 when\n"
    "stdout cannot be written, 2 on bad input, 4 when --max-memory is exceeded, 5 when intentions "
    "wait\n"
    "for what nothing can bring, 6 when an agent's budget (max_term_size, max_loop_iterations ...) "
    "dropped\n"
    "an intention no failure plan handled, 124 at --max-time, 129/130/143 on "
    "SIGHUP/SIGINT/SIGTERM.\n"
    "TEAMD_PATH (colon-separated folders) is searched for include()d files before teamd's own "
    "library.";

std::optional<double> whole_number(const std::string& text) {
  double value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

// Checks on the option's text, before CLI11 converts it; the message follows the name.
CLI::Validator at_least_zero() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto n = whole_number(text);
        return n && *n >= 0 ? "" : "needs a non-negative number, got '" + text + "'";
      },
      "", "at_least_zero");
}

CLI::Validator above_zero() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto n = whole_number(text);
        return n && *n > 0 ? "" : "needs a positive number, got '" + text + "'";
      },
      "", "above_zero");
}

CLI::Validator count_at_least_one() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto n = whole_number(text);
        const bool ok =
            n && *n >= 1 && *n <= 1e12 && *n == static_cast<double>(static_cast<std::size_t>(*n));
        return ok ? "" : "needs a positive integer, got '" + text + "'";
      },
      "", "count_at_least_one");
}

CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        return ec == std::errc() && ptr == text.data() + text.size() && !text.empty()
                   ? ""
                   : "needs a non-negative integer, got '" + text + "'";
      },
      "", "unsigned_integer");
}

CLI::Validator message_faults_spec() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto faults = parse_message_faults(text);
        return faults ? "" : faults.error().message;
      },
      "", "message_faults_spec");
}

// Both subcommands that run agents take --speed the same way.
void add_speed(CLI::App& command, double& speed) {
  command
      .add_option("--speed", speed,
                  "mission time runs X times faster than real time (.wait, timers, robots)")
      ->type_name("X")
      ->check(above_zero());
}

struct Parsed {
  RunOptions run;
  TestOptions test;
  std::vector<std::string> check_files;
  double threads = 0;
  std::string log_level;
  std::string message_faults;
};

// The web inspector (docs/inspector.md): --inspect [[HOST:]PORT], --inspect-token,
// --inspect-control.
void add_inspect(CLI::App& run, RunOptions& o) {
  run.add_option_function<std::string>(
         "--inspect", [&o](const std::string& address) { o.inspect = address; },
         "serve the web inspector on HOST:PORT (default 127.0.0.1:3272)")
      ->expected(0, 1)
      ->type_name("[[HOST:]PORT]")
      ->default_str("");
  run.add_option("--inspect-token", o.inspect_token,
                 "the inspector's access token (needed off loopback: ?token=T)")
      ->type_name("T");
  run.add_flag("--inspect-control", o.inspect_control,
               "the inspector may pause, step and resume agents");
}

void add_run(CLI::App& app, Parsed& p) {
  CLI::App* run = app.add_subcommand(
      "run", "run a MAS: a .mas2j project or one .asl agent (the default subcommand)");
  run->add_option("FILE", p.run.file, "the project (.mas2j) or agent (.asl) to run")
      ->required()
      ->type_name("");
  run->add_option(
         "--threads", p.threads,
         "worker threads running agents (default: one per core; 1 gives a deterministic schedule)")
      ->type_name("N")
      ->check(at_least_zero());
  add_speed(*run, p.run.runtime.speed);
  run->add_option("--max-time", p.run.runtime.max_time_s,
                  "stop with status 124 after this many seconds of real time")
      ->type_name("SECONDS")
      ->check(at_least_zero());
  run->add_option("--log-level", p.log_level, "the runtime's log on stderr (default: info)")
      ->type_name("LEVEL")
      ->check(CLI::IsMember(
          {"trace", "debug", "info", "warning", "warn", "error", "err", "critical", "off"}));
  run->add_flag("--fake-nxt", p.run.environments.fake_nxt,
                "replace every robot bound in the .mas2j by an in-process fake NXT");
  run->add_option("--seed", p.run.environments.seed,
                  "the fake NXTs' worlds and the sessions' jitter (default: 1)")
      ->type_name("N")
      ->check(unsigned_integer());
  run->add_option("--svg", p.run.environments.svg_path,
                  "write the fake arena with every robot's track here at the end")
      ->type_name("FILE");
  run->add_option("--arena", p.run.environments.arena_path,
                  "the fake NXTs' table (default: the rescue arena)")
      ->type_name("FILE");
  run->add_option(
         "--message-faults", p.message_faults,
         "faults in the agents' messages, e.g. delay=10-50,reorder=0.1,dup=0.05,drop=0.01,seed=7")
      ->type_name("SPEC")
      ->check(message_faults_spec());
  run->add_option("--max-agents", p.run.runtime.max_agents,
                  "at most N agents in the MAS (.create_agent included)")
      ->type_name("N")
      ->check(count_at_least_one());
  run->add_flag("--stats", p.run.stats,
                "at exit, print the peak heap and resident size, agents, reasoning cycles and "
                "messages on stderr");
  run->add_option("--host", p.run.distributed.host,
                  "run this host's agents of a MAS on several hosts (`at \"HOST\"`; default: the "
                  "first host named)")
      ->type_name("HOST");
  run->add_option("--broker", p.run.distributed.broker,
                  "the MQTT broker of a MAS on several hosts, over its MQTT(broker(...))")
      ->type_name("URL");
  run->add_option("--mqtt-user", p.run.distributed.username,
                  "the broker's user name (default: the host's name)")
      ->type_name("NAME");
  run->add_option("--mqtt-password-file", p.run.distributed.password_file,
                  "the broker's password, the file's first line (or $TEAMD_MQTT_PASSWORD)")
      ->type_name("FILE");
  run->add_option("--mqtt-cafile", p.run.distributed.cafile,
                  "TLS to the broker, trusting this CA certificate")
      ->type_name("FILE");
  add_inspect(*run, p.run);
  run->add_option("--max-memory", p.run.max_memory_mib,
                  "stop with status 4 above this resident memory (default: 3/4 of the machine's, "
                  "at most 8 GiB)")
      ->type_name("MIB")
      ->check(count_at_least_one());
}

void add_check(CLI::App& app, Parsed& p) {
  CLI::App* check = app.add_subcommand("check",
                                       "parse and validate sources and everything they reach "
                                       "(file:line:column diagnostics; status 2 on an error)");
  check->add_option("FILE", p.check_files, "agents (.asl) and projects (.mas2j)")
      ->required()
      ->type_name("");
}

void add_test(CLI::App& app, Parsed& p) {
  CLI::App* test = app.add_subcommand(
      "test",
      "run the AgentSpeak unit tests (@[test] plans) of files and folders, each in a fresh agent");
  test->add_option("FILE", p.test.inputs, ".asl files, and folders searched for them")
      ->required()
      ->type_name("");
  test->add_option("--timeout", p.test.timeout_ms,
                   "a test that has not ended after MS milliseconds fails (default: 5000)")
      ->type_name("MS")
      ->check(above_zero());
  test->add_option("--junit", p.test.junit, "also write a JUnit XML report")->type_name("FILE");
  test->add_option(
          "--message-faults", p.test.message_faults,
          "delay, reorder, duplicate or drop the agents' messages in every test without its own "
          "@[test, message_faults(\"...\")] (the run option's SPEC)")
      ->type_name("SPEC")
      ->check(message_faults_spec());
  add_speed(*test, p.test.speed);
  test->add_flag("-v,--verbose", p.test.verbose, "show the agents' log");
}

// `teamd FILE ...` and `teamd --threads 1 FILE` are runs: the subcommand goes in front.
std::vector<std::string> with_subcommand(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  static const char* const kTopLevel[] = {"run",    "check",      "test",     "-h",
                                          "--help", "--help-all", "--version"};
  bool top = false;
  for (const char* word : kTopLevel) top = top || (!args.empty() && args[0] == word);
  if (!args.empty() && !top) args.insert(args.begin(), "run");
  return args;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  CLI::App app(kDescription, "teamd");
  const std::string library = library_dir();
  app.set_version_flag("--version",
                       std::string("teamd ") + TEAMD_VERSION +
                           " (AgentSpeak library: " + (library.empty() ? "none" : library) + ")");
  app.set_help_all_flag("--help-all", "print the help of every subcommand and exit");
  app.require_subcommand(1);
  app.footer(kFooter);
  app.get_formatter()->column_width(26);
  Parsed p;
  add_run(app, p);
  add_check(app, p);
  add_test(app, p);

  std::vector<std::string> args = with_subcommand(argc, argv);
  if (args.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return 2;
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all, --version
    std::string command = "teamd";
    for (const CLI::App* sub : app.get_subcommands()) command += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s\n(%s --help gives the usage)\n", command.c_str(), e.what(),
                 command.c_str());
    return 2;
  }

  if (app.got_subcommand("check")) return run_check(p.check_files);
  if (app.got_subcommand("test")) return run_tests(p.test);
  p.run.runtime.threads = static_cast<unsigned>(p.threads);
  if (!p.log_level.empty()) spdlog::set_level(spdlog::level::from_str(p.log_level));
  if (!p.message_faults.empty())
    p.run.runtime.message_faults = *parse_message_faults(p.message_faults);
  return run_mas(std::move(p.run));
}

}  // namespace teamd
