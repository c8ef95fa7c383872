// teamwork.missing and teamwork.cover: the C++ functions, the internal actions through an
// agent, and their agreement with the AgentSpeak fallbacks of teamwork.asl.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mas/runtime.h"
#include "syntax/parse.h"
#include "teamwork_actions.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term a(const char* name) { return Term::atom(name); }

std::vector<Term> atoms(std::initializer_list<const char*> names) {
  std::vector<Term> out;
  for (const char* n : names) out.push_back(a(n));
  return out;
}

std::string show(const std::optional<std::vector<teamwork::Offer>>& team) {
  if (!team) return "none";
  std::vector<Term> members;
  for (const auto& m : *team) members.push_back(Term::list({m.agent, Term::list(m.provides)}));
  return to_string(Term::list(members));
}

TEST(TeamworkMissing, IsASortedSetDifference) {
  EXPECT_EQ(
      to_string(Term::list(teamwork::missing(atoms({"r3", "r1", "r2", "r1"}), atoms({"r2"})))),
      "[r1,r3]");
  EXPECT_EQ(to_string(Term::list(teamwork::missing(atoms({"r1"}), atoms({"r1", "r2"})))), "[]");
  EXPECT_EQ(to_string(Term::list(teamwork::missing({}, atoms({"r1"})))), "[]");
}

TEST(TeamworkCover, TwoVolunteersForOneRequirementChoosesTheFirstByName) {
  std::vector<teamwork::Offer> offers{{a("doctor2"), atoms({"r2"})}, {a("doctor1"), atoms({"r2"})}};
  EXPECT_EQ(show(teamwork::cover(atoms({"r2"}), offers)), "[[doctor1,[r2]]]");
  EXPECT_EQ(show(teamwork::cover(atoms({"r2"}), offers, teamwork::CoverPolicy::all)),
            "[[doctor1,[r2]],[doctor2,[r2]]]");
}

TEST(TeamworkCover, PrefersFewerMembers) {
  std::vector<teamwork::Offer> offers{{a("a"), atoms({"r1"})},
                                      {a("b"), atoms({"r2"})},
                                      {a("c"), atoms({"r3"})},
                                      {a("z"), atoms({"r1", "r2", "r3"})}};
  EXPECT_EQ(show(teamwork::cover(atoms({"r1", "r2", "r3"}), offers)), "[[z,[r1,r2,r3]]]");
}

TEST(TeamworkCover, AssignsOnlyMissingRequirementsAndMergesOffers) {
  std::vector<teamwork::Offer> offers{{a("e"), atoms({"r4", "r1"})}, {a("d"), atoms({"r2"})},
                                      {a("c"), atoms({"r3", "r2"})}, {a("b"), atoms({"r1", "r5"})},
                                      {a("a"), atoms({"r4"})},       {a("e"), atoms({"r3"})}};
  EXPECT_EQ(show(teamwork::cover(atoms({"r1", "r2", "r3", "r4"}), offers)),
            "[[c,[r2,r3]],[e,[r1,r3,r4]]]");
}

TEST(TeamworkCover, NoCover) {
  std::vector<teamwork::Offer> offers{{a("a"), atoms({"r2"})}, {a("b"), atoms({"r3"})}};
  EXPECT_EQ(show(teamwork::cover(atoms({"r2", "r9"}), offers)), "none");
  EXPECT_EQ(show(teamwork::cover(atoms({"r2", "r9"}), offers, teamwork::CoverPolicy::all)), "none");
  EXPECT_EQ(show(teamwork::cover({}, offers)), "[]");
}

TEST(TeamworkCover, ManyVolunteersAreCoveredGreedily) {
  std::vector<teamwork::Offer> offers;
  for (int i = 0; i < 30; ++i) {
    std::string name = "v" + std::to_string(100 + i);
    offers.push_back({Term::atom(name), {Term::atom("r" + std::to_string(i % 5))}});
  }
  auto team = teamwork::cover(atoms({"r0", "r1", "r2", "r3", "r4"}), offers);
  ASSERT_TRUE(team);
  EXPECT_EQ(team->size(), 5u);
  EXPECT_EQ(show(team), "[[v100,[r0]],[v101,[r1]],[v102,[r2]],[v103,[r3]],[v104,[r4]]]");
}

// An agent compares the internal actions with the library's AgentSpeak fallbacks.
Term counted_need(const char* name, double k) {
  return Term::structure(intern("count"), {a(name), Term::number(k)});
}

// count(R, K): K distinct members providing R; an agent's own R counts as one.
TEST(TeamworkCover, CountedRequirementsNeedThatManyDistinctMembers) {
  std::vector<teamwork::Offer> offers{
      {a("c"), atoms({"arm"})}, {a("a"), atoms({"arm"})}, {a("b"), atoms({"arm", "eye"})}};
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 2)}, offers)), "[[a,[arm]],[b,[arm]]]");
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 2), a("eye")}, offers)),
            "[[a,[arm]],[b,[arm,eye]]]");
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 4)}, offers)), "none");
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 3)}, offers, teamwork::CoverPolicy::all)),
            "[[a,[arm]],[b,[arm]],[c,[arm]]]");
  std::vector<teamwork::Offer> same{{a("a"), atoms({"arm"})}, {a("a"), atoms({"arm"})}};
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 2)}, same)), "none");
  EXPECT_EQ(
      to_string(Term::list(teamwork::missing({counted_need("arm", 2), a("eye")}, atoms({"arm"})))),
      "[arm,eye]");
  EXPECT_EQ(to_string(Term::list(teamwork::missing({a("eye"), counted_need("arm", 3)}, {}))),
            "[count(arm,3),eye]");
}

TEST(TeamworkCover, CountedRequirementsAreCoveredGreedilyToo) {
  std::vector<teamwork::Offer> offers;
  for (int i = 0; i < 30; ++i)
    offers.push_back({a(("v" + std::to_string(10 + i)).c_str()), atoms({"arm"})});
  auto team = teamwork::cover({counted_need("arm", 3)}, offers);
  ASSERT_TRUE(team);
  EXPECT_EQ(team->size(), 3u);
  EXPECT_EQ(show(teamwork::cover({counted_need("arm", 31)}, offers)), "none");
}

TEST(TeamworkCover, InternalActionsAgreeWithTheAgentSpeakFallbacks) {
  std::vector<std::string> lines;
  RuntimeOptions options;
  options.threads = 1;
  options.library_paths = {std::string(TEAMD_SOURCE_DIR) + "/teamwork"};
  options.output = [&](std::string_view line) { lines.emplace_back(line); };
  Runtime runtime(options);
  register_teamwork_actions(runtime.internal_actions());
  ParseOptions parse;
  parse.library_paths = options.library_paths;
  const std::string file =
      std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/equivalence/compare.asl";
  auto program = parse_agent_file(file, parse);
  ASSERT_TRUE(program.ok());
  ASSERT_TRUE(runtime.add_agent("compare", *program.value, "file:compare.asl"));
  EXPECT_EQ(runtime.run(), 0);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_EQ(all.find("differ"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] cover 1 same [[doctor1,[r2]]]"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] cover 4 same none"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] cover 6 same [[c,[r2,r3]],[e,[r1,r3,r4]]]"), std::string::npos)
      << all;
  EXPECT_NE(all.find("[compare] cover 9 same [[b,[r1]],[c,[r2]]]"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] cover 10 same [[a,[r1,r2]]]"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] cover 11 same [[c,[r1]]]"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] missing 1 same [r1,r3]"), std::string::npos) << all;
  EXPECT_NE(all.find("[compare] done"), std::string::npos) << all;
}

// The library finds out whether the C++ helpers are there by a probe, not by an error
// text; with them it knows the clock's speed (its real-time floor in mission ms).
std::string probe(bool registered) {
  std::vector<std::string> lines;
  RuntimeOptions options;
  options.threads = 1;
  options.speed = 4;
  options.library_paths = {std::string(TEAMD_SOURCE_DIR) + "/teamwork"};
  options.output = [&](std::string_view line) { lines.emplace_back(line); };
  Runtime runtime(options);
  if (registered) register_teamwork_actions(runtime.internal_actions());
  ParseOptions parse;
  parse.library_paths = options.library_paths;
  const std::string file =
      std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/equivalence/probe.asl";
  auto program = parse_agent_file(file, parse);
  if (!program.ok()) return "parse error";
  if (!runtime.add_agent("probe", *program.value, "file:probe.asl")) return "add error";
  runtime.run();
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return all;
}

TEST(TeamworkCover, TheLibraryProbesForItsHelpers) {
  EXPECT_EQ(probe(true), "[probe] impl cpp floor 8000 cover [[b,[r1]]]\n");
  EXPECT_EQ(probe(false), "[probe] impl asl floor 2000 cover [[b,[r1]]]\n");
}

}  // namespace
}  // namespace teamd
