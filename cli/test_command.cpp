// The test command: finds the @[test] plans of each file, runs each in a runtime of its own
// (one thread, the file's beliefs, rules and plans, a driver goal that posts the test's goal)
// and reports how each ended.
#include "cli/test_command.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/junit_report.h"
#include "cli/library_path.h"
#include "cli/test_actions.h"
#include "cli/test_scenario.h"
#include "mas/runtime.h"
#include "syntax/parse.h"
#include "teamwork_actions.h"
#include "terms/term_print.h"

namespace teamd {
// Named, so that a unity batch with run.cpp keeps the two files' helpers apart.
namespace test_command {

namespace fs = std::filesystem;

// The driver: posts the test's goal and reports how it ended.
constexpr const char* kDriverPlans[] = {
    "@teamd__run_test +!teamd__run_test(G) <- !G; teamd_test.finished.",
    "@teamd__run_test_failed -!teamd__run_test(G)[error(E)|Annots] <- teamd_test.plan_failed(E, "
    "Annots).",
};

// A failure's code_src as Jason writes it ("file:a.asl", relative to the project folder,
// which for a test is the test file's) as a path the user can open.
std::string source_path(std::string src, const fs::path& test_file) {
  if (src.starts_with("file:")) src.erase(0, 5);
  fs::path p(src);
  // The file itself: its name (the agent's url) or the path it was given by (a plan's source).
  if (p == test_file.filename() || p.lexically_normal() == test_file.lexically_normal())
    return test_file.string();
  if (p.is_relative()) p = test_file.parent_path() / p;
  return p.lexically_normal().string();
}

std::vector<std::string> search_path() {
  std::vector<std::string> paths = library_paths();
  // Last: teamd's harness stands in for Jason's only when that is not found first.
  if (std::string dir = testing_dir(); !dir.empty()) paths.push_back(std::move(dir));
  return paths;
}

struct TestCase {
  PlanPtr plan;
  std::string name;
  double timeout_ms = 0;
  bool initial_goals = false;
  std::string message_faults;  // @[test, message_faults("delay=0-50,seed=3")]
  ScenarioOptions scenario;    // @[test, mas2j("team.mas2j")] (and fake_nxt): a whole project's run
  double speed = 0;            // @[test, speed(X)]: wins over --speed
};

// @[test] and @name[test] plans for achievement goals, once per goal.
std::vector<TestCase> find_tests(const AgentProgram& program, double default_timeout) {
  std::vector<TestCase> tests;
  const AtomId test = intern("test");
  for (const PlanPtr& plan : program.plans) {
    if (plan->trigger.op != TriggerOp::add || plan->trigger.type != TriggerType::achieve) continue;
    TestCase c{plan, to_string(plan->trigger.literal), default_timeout, false, {}, {}, 0};
    bool is_test = false;
    for (const Term& a : list_items(plan->label.annots())) {
      if (a.is_atom() && a.atom_id() == test) is_test = true;
      if (a.is_atom() && atom_name(a.atom_id()) == "initial_goals") c.initial_goals = true;
      if (a.is_structure() && atom_name(a.functor()) == "timeout" && a.arity() == 1 &&
          a.arg(0).is_number())
        c.timeout_ms = a.arg(0).number_value();
      if (a.is_structure() && atom_name(a.functor()) == "message_faults" && a.arity() == 1 &&
          a.arg(0).is_string())
        c.message_faults = std::string(a.arg(0).string_value());
      if (a.is_structure() && atom_name(a.functor()) == "mas2j" && a.arity() == 1 &&
          a.arg(0).is_string())
        c.scenario.mas2j = std::string(a.arg(0).string_value());
      if (a.is_atom() && atom_name(a.atom_id()) == "fake_nxt") c.scenario.fake_nxt = true;
      if (a.is_structure() && atom_name(a.functor()) == "speed" && a.arity() == 1 &&
          a.arg(0).is_number() && a.arg(0).number_value() > 0)
        c.speed = a.arg(0).number_value();
    }
    if (!is_test) continue;
    if (std::any_of(tests.begin(), tests.end(),
                    [&](const TestCase& t) { return t.name == c.name; }))
      continue;
    tests.push_back(std::move(c));
  }
  return tests;
}

// A file in a folder is a test file when it parses and has a test plan; one that does not
// parse counts as bad input only when its text seems to label a plan `test`.
bool looks_like_tests(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::regex label(R"(@[\w.]*\s*\[[^\]]*\btest\b)");
  return std::regex_search(text, label);
}

struct Totals {
  int passed = 0;
  int failed = 0;
  bool bad_input = false;
  int interrupted = 0;  // 130/143
};

// Jason's own test_assert.asl, when it is found and used, records each assertion as a
// belief test(Test, passed|failed, Src, Line)[Assertion] and goes on after a failed one.
struct JasonResults {
  int passed = 0;
  std::string failure;  // the first failed one
  std::uint32_t line = 0;
};

JasonResults jason_results(Runtime& runtime, const std::string& agent_name) {
  JasonResults out;
  Agent* agent = runtime.find_agent(agent_name);
  if (!agent) return out;
  const AtomId test = intern("test");
  for (const BeliefPtr& b : agent->beliefs().all()) {
    const Term& t = b->literal;
    if (b->is_rule() || t.functor() != test || t.arity() != 4 || !t.arg(1).is_atom()) continue;
    const std::string_view verdict = atom_name(t.arg(1).atom_id());
    if (verdict == "passed") ++out.passed;
    if (verdict != "failed" || !out.failure.empty()) continue;
    std::string what;
    for (const Term& a : list_items(t.annots()))
      if (!(a.is_structure() && atom_name(a.functor()) == "source"))
        what += (what.empty() ? "" : ", ") + to_string(a);
    out.failure =
        (what.empty() ? std::string("an assertion") : what) + " failed (Jason's test_assert.asl)";
    if (t.arg(3).is_number()) out.line = static_cast<std::uint32_t>(t.arg(3).number_value());
  }
  return out;
}

TestCaseResult run_test(const std::string& file, const AgentProgram& base, const TestCase& test,
                        const TestOptions& options, const std::vector<PlanPtr>& driver,
                        int& interrupted) {
  TestRecord record;
  std::string captured;
  std::mutex captured_mutex;
  RuntimeOptions ro;
  ro.threads = 1;
  ro.speed = test.speed > 0 ? test.speed : options.speed;
  // The limit is real time, but never less than its mission time: a mission slowed below real
  // time (--speed 0.25: a slow build's tests, tests/sanitizer_pace.h) keeps all of it.
  ro.max_time_s = test.timeout_ms / 1000.0 / std::min(1.0, ro.speed);
  ro.library_paths = search_path();
  if (!options.verbose) {
    ro.output = [&](std::string_view line) {
      std::lock_guard lock(captured_mutex);
      captured.append(line);
      if (!line.ends_with('\n')) captured += '\n';
    };
  }
  std::string setup_error;
  if (const std::string& spec =
          test.message_faults.empty() ? options.message_faults : test.message_faults;
      !spec.empty()) {
    if (auto faults = parse_message_faults(spec))
      ro.message_faults = *faults;
    else
      setup_error = "message_faults: " + faults.error().message;
  }
  Runtime runtime(ro);
  record.stop = [&runtime] { runtime.stop(0); };
  register_teamwork_actions(runtime.internal_actions());
  register_test_actions(runtime.internal_actions(), record);
  if (!test.scenario.mas2j.empty()) report_stop_mas_to(runtime, fs::path(file).stem().string());

  AgentProgram program = base;
  if (!test.initial_goals) program.goals.clear();
  for (const PlanPtr& p : driver) program.plans.push_back(p);
  program.goals.push_back(
      InitialGoal{Term::structure(intern("teamd__run_test"), {test.plan->trigger.literal}),
                  test.plan->var_count, test.plan->pos});

  TestCaseResult result;
  result.name = test.name;
  const auto start = std::chrono::steady_clock::now();
  const fs::path path(file);
  int status = 0;
  std::string load_error;
  // A project of no agents named after the file: .create_agent finds sources beside it. A
  // scenario's project: its agents, beside the test agent.
  MasProject project;
  project.name = path.stem().string();
  std::error_code ec;
  project.file = fs::absolute(path, ec).string();
  if (ec) project.file = file;
  if (!test.scenario.mas2j.empty() && setup_error.empty())
    setup_error = prepare_scenario(runtime, file, test.scenario, project);
  if (!setup_error.empty()) {
    load_error = setup_error;
  } else if (auto loaded = runtime.load(project); !loaded) {
    load_error = loaded.error().message;
  } else if (auto added = runtime.add_agent(path.stem().string(), program,
                                            "file:" + path.filename().string());
             !added) {
    load_error = added.error().message;
  } else {
    status = runtime.run();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const JasonResults jason = jason_results(runtime, path.stem().string());
  std::lock_guard lock(record.mutex);
  result.assertions = record.assertions + jason.passed;
  if (record.end != TestRecord::End::failed && !jason.failure.empty()) {
    record.end = TestRecord::End::failed;
    record.message = jason.failure;
    record.line = jason.line;
  }
  std::string where = file;
  std::uint32_t line = test.plan->pos.line;
  if (record.end == TestRecord::End::passed) {
    result.passed = true;
    return result;
  }
  std::string why;
  if (!load_error.empty()) {
    why = load_error;
  } else if (record.end == TestRecord::End::failed) {
    why = record.message;
    if (!record.file.empty()) where = source_path(record.file, path);
    if (record.line > 0) line = record.line;
  } else if (status == 124) {
    char text[64];
    std::snprintf(text, sizeof text, "timed out after %g ms", test.timeout_ms);
    why = text;
  } else if (status == 130 || status == 143) {
    interrupted = status;
    why = "interrupted";
  } else {
    why = "the run ended before the test's goal did (.stopMAS, or nothing left to do)";
  }
  result.message = where + ":" + std::to_string(line) + ": " + why;
  std::printf("FAIL %s:%u %s: %s\n", where.c_str(), line, test.name.c_str(), why.c_str());
  if (!captured.empty()) {
    std::string indented;
    std::size_t from = 0;
    while (from < captured.size()) {
      const std::size_t to = captured.find('\n', from);
      indented += "    " + captured.substr(from, to - from) + "\n";
      from = to == std::string::npos ? captured.size() : to + 1;
    }
    std::fflush(stdout);
    std::fprintf(stderr, "  output of %s:\n%s", test.name.c_str(), indented.c_str());
  }
  return result;
}

void run_file(const std::string& file, bool named, const TestOptions& options,
              const std::vector<PlanPtr>& driver, Totals& totals,
              std::vector<TestSuiteResult>& suites) {
  ParseOptions parse_options;
  parse_options.library_paths = search_path();
  parse_options.warn_singletons = false;
  auto program = parse_agent_file(file, parse_options);
  if (!program.ok()) {
    if (!named && !looks_like_tests(file)) return;
    std::string first;
    for (const Diagnostic& d : program.diagnostics) {
      if (d.severity != Diagnostic::Severity::error) continue;
      const std::string text = format_diagnostic(d);
      if (first.empty()) first = text.substr(0, text.find('\n'));
      std::fprintf(stderr, "%s\n", text.c_str());
    }
    std::fprintf(stderr, "teamd test: %s skipped: it does not load\n", file.c_str());
    totals.bad_input = true;
    suites.push_back(TestSuiteResult{file, first.empty() ? "does not load" : first, {}});
    return;
  }
  const std::vector<TestCase> tests = find_tests(*program.value, options.timeout_ms);
  if (tests.empty()) {
    if (named) {
      std::fprintf(stderr, "teamd test: %s has no test plans (@[test] +!goal <- ...)\n",
                   file.c_str());
      totals.bad_input = true;
    }
    return;
  }
  TestSuiteResult suite{file, "", {}};
  for (const TestCase& test : tests) {
    TestCaseResult r = run_test(file, *program.value, test, options, driver, totals.interrupted);
    if (r.passed) {
      std::printf("PASS %s %s (%d assertion%s, %.0f ms)\n", file.c_str(), r.name.c_str(),
                  r.assertions, r.assertions == 1 ? "" : "s", r.seconds * 1000);
      ++totals.passed;
    } else {
      ++totals.failed;
    }
    suite.cases.push_back(std::move(r));
    if (totals.interrupted) break;
  }
  suites.push_back(std::move(suite));
}

int run(const TestOptions& options) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  spdlog::set_default_logger(spdlog::stderr_color_mt("teamd"));
  std::vector<PlanPtr> driver;
  for (const char* text : kDriverPlans) {
    auto plan = parse_plan(text, "");
    if (!plan.ok()) {
      std::fprintf(
          stderr, "teamd test: internal error in the test driver: %s\n",
          plan.diagnostics.empty() ? "" : format_diagnostic(plan.diagnostics.front()).c_str());
      return 2;
    }
    driver.push_back(*plan.value);
  }
  Totals totals;
  std::vector<TestSuiteResult> suites;
  for (const std::string& input : options.inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      std::vector<std::string> files;
      for (auto it = fs::recursive_directory_iterator(
               input, fs::directory_options::skip_permission_denied, ec);
           !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec) && it->path().extension() == ".asl")
          files.push_back(it->path().string());
      std::sort(files.begin(), files.end());
      const int before = totals.passed + totals.failed;
      for (const std::string& f : files) {
        run_file(f, false, options, driver, totals, suites);
        if (totals.interrupted) break;
      }
      if (totals.passed + totals.failed == before && !totals.interrupted) {
        std::fprintf(stderr, "teamd test: no test plans in any .asl file under %s\n",
                     input.c_str());
        totals.bad_input = true;
      }
    } else if (fs::is_regular_file(input, ec)) {
      run_file(input, true, options, driver, totals, suites);
    } else {
      std::fprintf(stderr, "teamd test: %s: no such file or folder\n", input.c_str());
      totals.bad_input = true;
    }
    if (totals.interrupted) break;
  }
  std::printf("%d passed, %d failed\n", totals.passed, totals.failed);
  std::fflush(stdout);
  if (!options.junit.empty()) {
    std::string problem;
    if (!write_junit(options.junit, suites, problem)) {
      std::fprintf(stderr, "teamd test: %s\n", problem.c_str());
      totals.bad_input = true;
    }
  }
  if (totals.interrupted) return totals.interrupted;
  if (totals.bad_input) return 2;
  return totals.failed > 0 ? 1 : 0;
}

}  // namespace test_command

int run_tests(const TestOptions& options) { return test_command::run(options); }

}  // namespace teamd
