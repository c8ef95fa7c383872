// `teamd test`: the real binary on the small test files of tests/test_command/files (and the
// teamwork library's tests written in that form): its lines, counts, exit statuses and
// JUnit report.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/agent_fixture.h"

namespace teamd {
namespace {

using testing::run_teamd;
using testing::TempDir;

std::string files() { return std::string(TEAMD_SOURCE_DIR) + "/tests/test_command/files/"; }

testing::ProcessResult teamd_test(std::vector<std::string> args, int limit_ms = 60000) {
  args.insert(args.begin(), "test");
  return run_teamd(args, -1, SIGTERM, limit_ms);
}

bool has_line(const std::string& out, const std::string& pattern) {
  return std::regex_search(out, std::regex("(^|\n)" + pattern + "(\n|$)"));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TeamdTest, EveryAssertionHoldingPasses) {
  auto r = teamd_test({files() + "passing.asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string f = files() + "passing.asl";
  EXPECT_TRUE(has_line(r.out, "PASS " + f + " test_equals \\(6 assertions, [0-9]+ ms\\)")) << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS " + f + " test_beliefs \\(4 assertions, [0-9]+ ms\\)"))
      << r.out;
  EXPECT_TRUE(
      has_line(r.out, "PASS " + f + " test_lists_and_numbers \\(7 assertions, [0-9]+ ms\\)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS " + f + " test_fresh_agent \\(1 assertion, [0-9]+ ms\\)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "4 passed, 0 failed")) << r.out;
  EXPECT_EQ(count(r.out, "\n"), 5) << r.out;
}

TEST(TeamdTest, FailuresNameTheLineAndTheReason) {
  auto r = teamd_test({files() + "failing.asl"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string f = files() + "failing.asl";
  EXPECT_TRUE(has_line(r.out, "PASS " + f + " test_passes \\(1 assertion, [0-9]+ ms\\)")) << r.out;
  // the first failed assertion ends the test: line 12, not 11 (holds) nor the .print
  EXPECT_TRUE(
      has_line(r.out, "FAIL " + f + ":12 test_wrong_value: assert_equals: expected 3 but got 4"))
      << r.out;
  EXPECT_EQ(r.err.find("not reached"), std::string::npos) << r.err;
  // an uncaught failure of the plan: the failed step's line
  EXPECT_TRUE(has_line(r.out, "FAIL " + f + ":19 test_failing_plan: the plan failed \\(.*"))
      << r.out;
  EXPECT_TRUE(has_line(
      r.out,
      "FAIL " + f + ":22 test_no_plan: the plan failed \\(no_relevant\\): .*undefined_goal.*"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "FAIL " + f + ":25 test_forced: force_failure: told to fail"))
      << r.out;
  EXPECT_TRUE(
      has_line(r.out, "FAIL " + f + ":28 test_quoted: assert_equals: expected .* but got .*"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "1 passed, 5 failed")) << r.out;
}

TEST(TeamdTest, ATestThatDoesNotEndTimesOut) {
  auto r = teamd_test({files() + "timeout.asl", "--timeout", "400"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string f = files() + "timeout.asl";
  EXPECT_TRUE(has_line(r.out, "FAIL " + f + ":3 test_forever: timed out after 400 ms")) << r.out;
  EXPECT_TRUE(has_line(r.out, "FAIL " + f + ":6 test_own_limit: timed out after 200 ms")) << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS " + f + " test_quick \\(1 assertion, [0-9]+ ms\\)")) << r.out;
  EXPECT_TRUE(has_line(r.out, "1 passed, 2 failed")) << r.out;
  // a failed test's agent output is shown on stderr
  EXPECT_NE(r.err.find("[timeout] waiting"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 10);
}

TEST(TeamdTest, JasonStyleFilesRunWithTeamdsHarness) {
  auto r = teamd_test({files() + "jason_style.asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "PASS .*jason_style.asl test_sum \\(1 assertion, [0-9]+ ms\\)"))
      << r.out;
  EXPECT_TRUE(
      has_line(r.out, "PASS .*jason_style.asl test_make_rain \\(2 assertions, [0-9]+ ms\\)"))
      << r.out;
}

TEST(TeamdTest, JasonJarTestAssertIncludeIsTeamds) {
  auto r = teamd_test({files() + "jason_jar.asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "PASS .*jason_jar.asl test_jar_include \\(1 assertion, [0-9]+ ms\\)"))
      << r.out;
}

// A test_assert.asl found beside the file (Jason's own, say) is used, and its test/4
// beliefs are read: a failed one fails the test.
TEST(TeamdTest, AFoundHarnessIsUsedAndItsFailedBeliefsCount) {
  auto r = teamd_test({files() + "jason_own/uses_jasons.asl"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "PASS .*uses_jasons.asl test_good \\(1 assertion, [0-9]+ ms\\)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out,
                       "FAIL .*uses_jasons.asl:4 test_bad: assert_equals\\(1,2\\) failed "
                       "\\(Jason's test_assert.asl\\)"))
      << r.out;
}

TEST(TeamdTest, InitialGoalsRunOnlyWhenATestAsks) {
  auto r = teamd_test({files() + "initial_goals.asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "2 passed, 0 failed")) << r.out;
}

TEST(TeamdTest, AFolderRunsEveryFileWithTests) {
  auto r = teamd_test({files() + "dir"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "PASS .*dir/a.asl test_a .*")) << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS .*dir/sub/b.asl test_b1 .*")) << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS .*dir/sub/b.asl test_b2 .*")) << r.out;
  EXPECT_TRUE(has_line(r.out, "3 passed, 0 failed")) << r.out;
  // helper.asl (no tests) and not_agentspeak.asl (no test labels) are left out quietly
  EXPECT_EQ(r.err, "") << r.err;
}

TEST(TeamdTest, BadInputExitsWith2) {
  auto parse = teamd_test({files() + "bad_syntax.asl"});
  EXPECT_EQ(parse.exit_code, 2) << parse.out << parse.err;
  EXPECT_TRUE(std::regex_search(parse.err, std::regex("bad_syntax.asl:4:[0-9]+: error:")))
      << parse.err;
  EXPECT_TRUE(has_line(parse.out, "0 passed, 0 failed")) << parse.out;
  EXPECT_EQ(teamd_test({files() + "no_tests.asl"}).exit_code, 2);
  EXPECT_EQ(teamd_test({files() + "missing.asl"}).exit_code, 2);
  EXPECT_EQ(teamd_test({}).exit_code, 2);
  EXPECT_EQ(teamd_test({files() + "passing.asl", "--timeout"}).exit_code, 2);
  EXPECT_EQ(teamd_test({files() + "passing.asl", "--timeout", "-5"}).exit_code, 2);
  EXPECT_EQ(teamd_test({files() + "passing.asl", "--bogus"}).exit_code, 2);
  // the good file's tests still run
  auto both = teamd_test({files() + "bad_syntax.asl", files() + "dir/a.asl"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(has_line(both.out, "1 passed, 0 failed")) << both.out;
}

TEST(TeamdTest, JUnitReportCountsAndEscapes) {
  TempDir dir;
  const std::string xml_path = (dir.path() / "report.xml").string();
  auto r = teamd_test({files() + "failing.asl", files() + "passing.asl", "--junit", xml_path});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string xml = slurp(xml_path);
  ASSERT_FALSE(xml.empty());
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites ", 0), 0u) << xml;
  EXPECT_NE(xml.find("<testsuites name=\"teamd test\" tests=\"10\" failures=\"5\" errors=\"0\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(count(xml, "<testsuite "), 2) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 10) << xml;
  EXPECT_EQ(count(xml, "<failure "), 5) << xml;
  EXPECT_NE(xml.find("tests=\"6\" failures=\"5\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("tests=\"4\" failures=\"0\""), std::string::npos) << xml;
  // "<a & 'b'>" and "x\"y" in a message, escaped
  EXPECT_NE(xml.find("&quot;&lt;a &amp; &apos;b&apos;&gt;&quot;"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("<a &"), std::string::npos) << xml;
  // well-formed for an XML parser, when python3 is there to say so
  if (std::system("python3 -c 'pass' >/dev/null 2>&1") == 0) {
    const std::string check =
        "python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
        "sys.exit(0 if len(r.findall('.//testcase')) == 10 and len(r.findall('.//failure')) == 5 "
        "else 1)\" " +
        xml_path;
    EXPECT_EQ(std::system(check.c_str()), 0) << xml;
  }
}

TEST(TeamdTest, JUnitReportHasAnErrorForAFileThatDoesNotLoad) {
  TempDir dir;
  const std::string xml_path = (dir.path() / "report.xml").string();
  auto r = teamd_test({files() + "bad_syntax.asl", "--junit", xml_path});
  EXPECT_EQ(r.exit_code, 2);
  const std::string xml = slurp(xml_path);
  EXPECT_EQ(count(xml, "<error "), 1) << xml;
  EXPECT_NE(xml.find("errors=\"1\""), std::string::npos) << xml;
}

TEST(TeamdTest, JUnitReportKeepsAMessageOfSeveralLines) {
  TempDir dir;
  const std::string file = dir.write(
      "lines.asl",
      "{ include(\"test_assert.asl\") }\n"
      "@[test] +!test_lines <- .concat(\"a\", \"\\n\", \"<b>\", S); !force_failure(S).\n");
  const std::string xml_path = (dir.path() / "report.xml").string();
  auto r = teamd_test({file, "--junit", xml_path});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string xml = slurp(xml_path);
  EXPECT_EQ(count(xml, "<failure "), 1) << xml;
  EXPECT_NE(xml.find("force_failure: a\n&lt;b&gt;"), std::string::npos) << xml;
}

// The teamwork library's own tests in `teamd test` form.
TEST(TeamdTest, TeamworkCoverTests) {
  auto r = teamd_test({std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "8 passed, 0 failed")) << r.out;
}

TEST(TeamdTest, RescueTests) {
  const std::string dir = std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/rescue/";
  auto r = teamd_test({dir + "formation_test.asl", dir + "alone_test.asl"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(has_line(r.out, "3 passed, 0 failed")) << r.out;
}

// .create_agent's sources are beside the test file also when it is named without a folder.
TEST(TeamdTest, CreatedAgentsSourcesAreBesideATestFileNamedAlone) {
  const std::string dir = std::string(TEAMD_SOURCE_DIR) + "/tests/teamwork/projects/rescue";
  const std::string command =
      "cd '" + dir + "' && '" + TEAMD_BINARY + "' test alone_test.asl >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

}  // namespace
}  // namespace teamd
