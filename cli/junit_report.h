// The JUnit XML report of `teamd test --junit FILE`: one testsuite per .asl file, one
// testcase per test, failure elements with the message; text escaped for XML 1.0.
#pragma once

#include <string>
#include <vector>

namespace teamd {

struct TestCaseResult {
  std::string name;
  bool passed = false;
  std::string message;  // failures: "file:line: why"
  double seconds = 0;
  int assertions = 0;
};

struct TestSuiteResult {
  std::string file;
  std::string error;  // the file could not be run (parse errors): one <error> case
  std::vector<TestCaseResult> cases;
};

// Text for XML content or an attribute value: & < > " ' escaped; characters XML 1.0
// cannot hold (controls other than tab, newline, carriage return) written as \xNN.
std::string xml_escape(std::string_view text);

// The whole document. Returns false (and why) when the file cannot be written.
bool write_junit(const std::string& path, const std::vector<TestSuiteResult>& suites,
                 std::string& problem);

}  // namespace teamd
