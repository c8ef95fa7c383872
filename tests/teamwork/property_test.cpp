// Property tests of the teamwork library under message faults (teamd --message-faults): for several
// seeds and fault mixes, a three-role team (tests/teamwork/projects/property/) either does
// every item through every action exactly once, or ends impossible for the true reason (its
// only checker was killed); never a stall (--max-time), never a false loss. The long form,
// 200 runs, is scripts/teamwork_stress.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sanitizer_pace.h"

namespace {

struct FaultRun {
  int status = -1;
  std::string out;
  int count(const std::string& text) const {
    int n = 0;
    for (std::size_t at = out.find(text); at != std::string::npos; at = out.find(text, at + 1)) ++n;
    return n;
  }
  bool has(const std::string& text) const { return out.find(text) != std::string::npos; }
};

FaultRun teamd(const std::string& project, double speed, const std::string& faults) {
  const std::string cmd =
      std::string(TEAMD_BINARY) + " --threads 2 --speed " + teamd::testing::paced_speed_arg(speed) +
      " --max-time 60 --message-faults " + faults + " " + std::string(TEAMD_SOURCE_DIR) +
      "/tests/teamwork/projects/property/" + project + ".mas2j 2>&1";
  FaultRun run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

// The faults really happened (the test cannot pass because they did not).
void expect_faults_happened(const FaultRun& r, bool duplicates) {
  std::smatch m;
  const std::regex counts(
      R"((\d+) messages, (\d+) delayed, (\d+) overtaken, (\d+) duplicated, (\d+) dropped)");
  ASSERT_TRUE(std::regex_search(r.out, m, counts)) << r.out;
  EXPECT_GT(std::stoi(m[1]), 50) << r.out;
  EXPECT_GT(std::stoi(m[2]), 50) << r.out;
  if (duplicates) {
    EXPECT_GT(std::stoi(m[4]), 0) << r.out;
  }
}

// Each item through each action: exactly once (all), or at most once.
void expect_each_once(const FaultRun& r, bool all) {
  for (int k = 1; k <= 4; ++k) {
    const std::string item = "item(" + std::to_string(k) + ")";
    for (const char* action : {"find ", "fix ", "check "}) {
      const int n = r.count(std::string("DID ") + action + item);
      if (all) {
        EXPECT_EQ(n, 1) << action << item << "\n" << r.out;
      } else {
        EXPECT_LE(n, 1) << action << item << "\n" << r.out;
      }
    }
  }
}

const std::vector<std::string> kMixes = {
    "delay=0-50,reorder=0.2",
    "delay=0-20,reorder=0.3,dup=0.3",
    "delay=5-50,dup=0.1,drop=0.02",
};

TEST(TeamworkUnderFaults, EveryItemOnceNoStallNoFalseLoss) {
  for (std::size_t mix = 0; mix < kMixes.size(); ++mix) {
    for (int seed = 1; seed <= 2; ++seed) {
      const std::string faults =
          kMixes[mix] + ",seed=" + std::to_string(seed * 7 + static_cast<int>(mix));
      SCOPED_TRACE(faults);
      FaultRun r = teamd("chain", 200, faults);
      EXPECT_EQ(r.status, 0) << r.out;
      EXPECT_TRUE(r.has("[boss] RESULT achieved")) << r.out;
      EXPECT_FALSE(r.has("LOST ")) << r.out;
      expect_each_once(r, true);
      expect_faults_happened(r, kMixes[mix].find("dup") != std::string::npos);
    }
  }
}

TEST(TeamworkUnderFaults, ALostFixerIsReplacedByTheOther) {
  FaultRun r = teamd("chain_lose_fixer", 200, "delay=0-50,reorder=0.2,dup=0.2,seed=3");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("[boss] KILL fixer2")) << r.out;
  EXPECT_TRUE(r.has("[boss] RESULT achieved")) << r.out;
  EXPECT_EQ(r.count("LOST "), r.count("LOST fixer2")) << r.out;  // nobody else
  expect_each_once(r, true);
}

TEST(TeamworkUnderFaults, TheOnlyCheckerLostTheTaskIsImpossibleForThatReason) {
  FaultRun r = teamd("chain_lose_checker", 200, "delay=0-50,reorder=0.2,dup=0.2,seed=5");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("[boss] KILL checker")) << r.out;
  EXPECT_TRUE(r.has("[boss] RESULT impossible uncovered([gauge])")) << r.out;
  EXPECT_EQ(r.count("LOST "), r.count("LOST checker")) << r.out;
  expect_each_once(r, false);
}

TEST(TeamworkUnderFaults, GrantsArrivingAfterTheMemberStoppedWaitingAreGivenUp) {
  // No real-time floor and a 2 ms (real) wait for a grant, with delays up to 30 ms: most
  // grants come late. The members give them up, the initiator releases them, the members
  // claim again: every item once, nobody lost, no stall (the library before: claims left
  // granted to members that never did the work, ended by a false loss).
  for (int seed = 1; seed <= 2; ++seed) {
    FaultRun r = teamd("chain_late", 10, "delay=0-30,reorder=0.2,seed=" + std::to_string(seed));
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(r.has("[boss] RESULT achieved")) << r.out;
    EXPECT_FALSE(r.has("LOST ")) << r.out;
    expect_each_once(r, true);
    expect_faults_happened(r, false);
  }
}

TEST(TaskDeadline, APassedDeadlineEndsTheTaskImpossible) {
  // Performs of 1 mission second, a deadline of 1.5: the find of item(1) ends, then the
  // deadline; nothing is done after it.
  FaultRun r = teamd("chain_deadline", 10, "delay=0-5,seed=1");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("[boss] RESULT impossible deadline")) << r.out;
  EXPECT_LT(r.count("DID "), 4) << r.out;
  EXPECT_FALSE(r.has("LOST ")) << r.out;
}

}  // namespace
