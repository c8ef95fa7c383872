// A fault stays where it happened: a plan that hits a runtime error is reported (agent, plan,
// file:line) and only its intention ends; an internal action or an environment action that
// fails or throws fails only its step. The other intentions and agents go on.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mas_fixture.h"
#include "process_fixture.h"

namespace teamd::reliability {
namespace {

// Runtime errors of plans, through the real teamd binary: each of `bad`'s intentions hits
// one, `good` keeps working meanwhile and ends the MAS.
TEST(RuntimeErrors, each_is_reported_with_its_line_and_the_mas_goes_on) {
  MissionDir dir;
  dir.write("bad.asl",
            "!constraint.\n"  // line 1
            "!test_goal.\n"
            "!index.\n"
            "!receiver.\n"
            "!missing.\n"
            "!handled.\n"
            "+!constraint <- 1 > 2; .print(never_constraint).\n"  // line 7
            "+!test_goal <- ?nothing(X); .print(never_test_goal).\n"
            "+!index <- .nth(5, [a, b], E); .print(never_index).\n"
            "+!receiver <- .send(nobody, tell, hello); .print(never_receiver).\n"
            "+!missing <- !no_plan_for_this; .print(never_missing).\n"
            "+!handled <- .nth(-1, [a], E).\n"
            "-!handled[error(E), code_line(L)] <- .print(\"handled \", E, \" at line \", L).\n");
  dir.write("good.asl",
            "!work(1).\n"
            "+!work(N) : N > 20 <- .print(\"good finished\"); .stopMAS.\n"
            "+!work(N) <- .wait(5); !work(N + 1).\n");
  const std::string mas2j = dir.write("errors.mas2j", "MAS errors {\n  agents: bad; good;\n}\n");
  ChildProcess teamd(teamd_args({mas2j, "--threads", "2", "--max-time", "60"}));
  const auto status = teamd.wait_exit(70000);
  wait_for_end_of_output(teamd);
  ASSERT_TRUE(status) << describe(teamd);
  EXPECT_EQ(*status, 0) << describe(teamd);
  const std::string out = teamd.out();
  EXPECT_NE(out.find("[good] good finished"), std::string::npos) << describe(teamd);
  // No step after a failure runs (the intention dumps show the rest of the body as Jason's do).
  EXPECT_EQ(out.find("[bad] never_"), std::string::npos) << describe(teamd);
  EXPECT_NE(out.find("[bad] handled "), std::string::npos) << describe(teamd);
  EXPECT_NE(out.find(" at line 12"), std::string::npos) << describe(teamd);
  // Each unhandled error names the goal and the source line of the failed step.
  EXPECT_NE(out.find("[bad] Found a goal for which there is no relevant plan: +!no_plan_for_this"),
            std::string::npos)
      << describe(teamd);
  for (const char* goal : {"constraint", "test_goal", "index", "receiver"}) {
    const std::string reported = std::string("[bad] No failure event was generated for +!") + goal;
    EXPECT_NE(out.find(reported), std::string::npos) << reported << "\n" << describe(teamd);
  }
  for (const char* line : {"code_line(7)", "code_line(8)", "code_line(9)", "code_line(10)"})
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << describe(teamd);
  EXPECT_EQ(teamd.err().find("terminate"), std::string::npos) << describe(teamd);
}

// A C++ environment: `refuse` fails through its callback, `explode` throws from execute()
// (a bug in the environment), anything else succeeds.
class FaultyEnvironment final : public Environment {
 public:
  void execute(const std::string&, const Term& action, ActionCallback done) override {
    const std::string name(atom_name(action.functor()));
    if (name == "explode") throw std::runtime_error("actuator on fire");
    if (name == "refuse") return done(ActionOutcome{false, "refused by the environment", Term()});
    done(ActionOutcome{});
  }
};

TEST(EnvironmentFaults, a_failing_or_throwing_environment_action_fails_only_its_step) {
  RuntimeOptions options = test_options();
  MasRun run;
  {
    std::mutex mutex;
    options.output = [&](std::string_view line) {
      std::lock_guard lock(mutex);
      run.lines.emplace_back(line);
    };
    Runtime runtime(options);
    runtime.set_environment(std::make_unique<FaultyEnvironment>());
    const std::vector<std::pair<std::string, std::string>> agents = {
        {"actor",
         "!a.\n!b.\n!c.\n"
         "+!a <- refuse; .print(never_a).\n"
         "-!a[error(E), error_msg(M)] <- .print(\"a failed: \", E, \": \", M).\n"
         "+!b <- explode; .print(never_b).\n"
         "-!b[error(E), error_msg(M)] <- .print(\"b failed: \", E, \": \", M).\n"
         "+!c <- .wait(20); move; .print(\"c moved\").\n"},
        {"other", "!g.\n+!g <- .wait(50); move; .print(\"still here\").\n"}};
    for (const auto& [name, source] : agents) {
      ParseOptions parse_options;
      parse_options.warn_singletons = false;
      auto parsed = parse_agent_text(source, name + ".asl", parse_options);
      ASSERT_TRUE(parsed.ok());
      ASSERT_TRUE(runtime.add_agent(name, *parsed.value, "file:" + name + ".asl").ok());
    }
    run.status = runtime.run();
  }
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("[actor] a failed: action_failed: refused by the environment")) << run.text();
  EXPECT_TRUE(run.has("[actor] b failed: action_failed: ")) << run.text();
  EXPECT_TRUE(run.has("actuator on fire")) << run.text();
  EXPECT_TRUE(run.has("[actor] c moved")) << run.text();
  EXPECT_TRUE(run.has("[other] still here")) << run.text();
  EXPECT_FALSE(run.has("never_")) << run.text();
}

}  // namespace
}  // namespace teamd::reliability
