// Issue 14, defect 7: adding plans and beliefs is near-linear. PlanLibrary::add compared each
// plan with every other (same_plan printed both, same_label scanned the library): 40,000
// plans took 22 s to load, a tellHow flood was quadratic too; BeliefBase::find_equal scanned
// a whole first-argument bucket: 40,000 beliefs b(0, I) took 14 s.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <mutex>
#include <string>

#include "mas_fixture.h"
#include "measures.h"
#include "sanitizer_pace.h"

namespace teamd::reliability {
namespace {

// CPU seconds of the process (the loading runs on this thread only; the runtime's workers
// have not started): the machine being loaded by other builds does not count.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The budgets, lengthened under a sanitizer as the other real-time margins are.
double budget(double s) { return s * teamd::testing::sanitizer_slowdown; }

// Parses `source` and adds it as agent `name`: the seconds that took (what the budgets are
// about), then runs the MAS for what it prints.
struct Loaded {
  double seconds = 0, cpu = 0;
  MasRun run;
};
Loaded load_and_run(const std::string& name, const std::string& source) {
  Loaded out;
  // 40,000 run-time adds take 1 s of CPU plain, over 60 s under TSan on a loaded machine.
  RuntimeOptions options = test_options({}, budget(60));
  std::mutex mutex;
  options.output = [&](std::string_view line) {
    std::lock_guard lock(mutex);
    out.run.lines.emplace_back(line);
  };
  Runtime runtime(options);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  ParseOptions parse_options;
  parse_options.warn_singletons = false;
  auto parsed = parse_agent_text(source, name + ".asl", parse_options);
  EXPECT_TRUE(parsed.ok());
  if (!parsed.ok()) return out;
  auto added = runtime.add_agent(name, *parsed.value, "file:" + name + ".asl");
  out.seconds = seconds_since(start);
  out.cpu = cpu_seconds() - cpu_start;
  EXPECT_TRUE(added.ok());
  out.run.status = runtime.run();
  return out;
}

// Near-linear, not a speed target (that is bench/'s): four times the plans or beliefs take
// well under ten times the CPU time (a quadratic load takes sixteen), whatever the machine
// or the sanitizer costs. The 0.5 s slack keeps a tiny first measurement from deciding.
bool near_linear(double small_cpu, double large_cpu) { return large_cpu < 10 * small_cpu + 0.5; }

std::string plans_source(int n) {
  std::string source =
      "!go.\n+!go <- .relevant_plans({+!p(_)}, L); .length(L, N); .print(N, \" plans\").\n";
  for (int i = 1; i <= n; ++i)
    source += "+!p(" + std::to_string(i) + ") <- .print(" + std::to_string(i) + ").\n";
  return source;
}

TEST(LoadingScale, two_hundred_thousand_plans_load_in_near_linear_time) {
  const Loaded small = load_and_run("few", plans_source(50000));
  const Loaded l = load_and_run("many", plans_source(200000));
  EXPECT_EQ(l.run.status, 0) << l.run.text();
  EXPECT_TRUE(small.run.has("50000 plans")) << small.run.text();
  EXPECT_TRUE(l.run.has("200000 plans")) << l.run.text();
  EXPECT_TRUE(near_linear(small.cpu, l.cpu))
      << small.cpu << " s for 50,000, " << l.cpu << " s for 200,000";
  std::printf("plans parsed and loaded: 50,000 in %.2f s, 200,000 in %.2f s of CPU\n", small.cpu,
              l.cpu);
}

std::string beliefs_source(int n) {
  std::string source =
      "!go.\n+!go <- .count(b(_, _), N); .print(N, \" beliefs\"); !more(0).\n"
      "+!more(I) : I < " +
      std::to_string(n) +
      " <- +c(0, I); !more(I + 1).\n"
      "+!more(_) <- .count(c(0, _), N); .print(N, \" added\").\n";
  for (int i = 0; i < n; ++i) source += "b(0, " + std::to_string(i) + ").\n";
  return source;
}

TEST(LoadingScale, forty_thousand_beliefs_sharing_a_first_argument_load_in_near_linear_time) {
  const Loaded small = load_and_run("few", beliefs_source(10000));
  const Loaded l = load_and_run("facts", beliefs_source(40000));
  EXPECT_EQ(l.run.status, 0) << l.run.text();
  EXPECT_TRUE(l.run.has("40000 beliefs")) << l.run.text();
  EXPECT_TRUE(l.run.has("40000 added")) << l.run.text();  // +c(0, I) at run time: front inserts
  EXPECT_TRUE(near_linear(small.cpu, l.cpu))
      << small.cpu << " s for 10,000, " << l.cpu << " s for 40,000";
  std::printf("initial beliefs b(0, I) loaded: 10,000 in %.2f s, 40,000 in %.2f s of CPU\n",
              small.cpu, l.cpu);
}

TEST(LoadingScale, a_tellhow_flood_is_not_quadratic) {
  const std::string sender =
      "!go.\n+!go <- for (.range(I, 1, 20000)) { .concat(\"+!q(\", I, \") <- .print(\", I, \").\", "
      "P);"
      " .send(receiver, tellHow, P) }; .send(receiver, tellHow, \"+!q(1) <- .print(1).\");"
      " .send(receiver, achieve, count).\n";
  const std::string receiver =
      "+!count <- .relevant_plans({+!q(_)}, L); .length(L, N); .print(N, \" told\"); .stopMAS.\n";
  const auto start = std::chrono::steady_clock::now();
  const MasRun run = run_agents({{"sender", sender}, {"receiver", receiver}}, test_options({}, 60));
  const double took = seconds_since(start);
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("20000 told")) << "the repeated plan is merged, not added: " << run.text();
  EXPECT_LT(took, budget(3.0));
  std::printf("tellHow flood: 20,001 plans told in %.2f s\n", took);
}

}  // namespace
}  // namespace teamd::reliability
