// Writing the JUnit XML report (the schema CI tools read: testsuites > testsuite > testcase
// with failure / error children).
#include "cli/junit_report.h"

#include <cstdio>
#include <fstream>

namespace teamd {
namespace {

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

std::string file_stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.size() > 4 && name.ends_with(".asl")) name.resize(name.size() - 4);
  return name;
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02X", u);
          out += hex;
        } else {
          out += c;
        }
    }
  }
  return out;
}

bool write_junit(const std::string& path, const std::vector<TestSuiteResult>& suites,
                 std::string& problem) {
  int tests = 0, failures = 0, errors = 0;
  double total = 0;
  for (const TestSuiteResult& s : suites) {
    if (!s.error.empty()) ++tests, ++errors;
    for (const TestCaseResult& c : s.cases) {
      ++tests;
      failures += c.passed ? 0 : 1;
      total += c.seconds;
    }
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"teamd test\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" time=\"" +
         seconds(total) + "\">\n";
  for (const TestSuiteResult& s : suites) {
    int f = 0;
    double t = 0;
    for (const TestCaseResult& c : s.cases) f += c.passed ? 0 : 1, t += c.seconds;
    const int n = static_cast<int>(s.cases.size()) + (s.error.empty() ? 0 : 1);
    xml += "  <testsuite name=\"" + xml_escape(s.file) + "\" tests=\"" + std::to_string(n) +
           "\" failures=\"" + std::to_string(f) + "\" errors=\"" + (s.error.empty() ? "0" : "1") +
           "\" skipped=\"0\" time=\"" + seconds(t) + "\">\n";
    const std::string classname = xml_escape(file_stem(s.file));
    if (!s.error.empty()) {
      xml += "    <testcase name=\"(load)\" classname=\"" + classname + "\" time=\"0.000\">\n";
      xml += "      <error message=\"" + xml_escape(s.error) + "\" type=\"load\">" +
             xml_escape(s.error) + "</error>\n";
      xml += "    </testcase>\n";
    }
    for (const TestCaseResult& c : s.cases) {
      xml += "    <testcase name=\"" + xml_escape(c.name) + "\" classname=\"" + classname +
             "\" time=\"" + seconds(c.seconds) + "\" assertions=\"" + std::to_string(c.assertions) +
             "\"";
      if (c.passed) {
        xml += "/>\n";
        continue;
      }
      xml += ">\n      <failure message=\"" + xml_escape(c.message) + "\" type=\"failure\">" +
             xml_escape(c.message) + "</failure>\n    </testcase>\n";
    }
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    problem = "cannot write " + path;
    return false;
  }
  out << xml;
  out.flush();
  if (!out) {
    problem = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace teamd
