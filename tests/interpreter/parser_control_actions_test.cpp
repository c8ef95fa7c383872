// The internal actions Jason's parser makes of if/while/for/fork, written by hand, are refused
// at load time with the construct to write instead (teamd runs those constructs as body steps).
#include <gtest/gtest.h>

#include <string>

#include "syntax/parse.h"

namespace teamd {
namespace {

TEST(ParseControlActions, HandWrittenControlActionsAreErrorsWithTheirPosition) {
  struct Case {
    std::string call;
    std::string construct;
  };
  for (const Case& c :
       {Case{".if_then_else(X > 0, { .print(a) }, { .print(b) })", "if (C)"},
        Case{".loop(X > 0, { .print(a) })", "while (C)"},
        Case{".foreach(p(X), { .print(X) })", "for (C)"},
        Case{".fork(and, { .print(a) }, { .print(b) })", "|&|"}, Case{".join", "|&|"}}) {
    const std::string text = "!t.\n+!t <- X = 1; " + c.call + "; .print(X).\n";
    auto parsed = parse_agent_text(text, "ctl.asl");
    ASSERT_FALSE(parsed.ok()) << c.call;
    ASSERT_FALSE(parsed.diagnostics.empty());
    const Diagnostic& d = parsed.diagnostics.front();
    EXPECT_EQ(d.line, 2u) << c.call;
    EXPECT_EQ(d.column, 15u) << c.call;
    EXPECT_NE(d.message.find(c.construct), std::string::npos) << d.message;
  }
}

TEST(ParseControlActions, TheConstructsThemselvesParse) {
  auto parsed = parse_agent_text(
      "+!t <- if (true) { .print(a) } else { .print(b) }; while (false) { .print(c) };\n"
      "       for (.member(X, [1])) { .print(X) }; (.print(d) |&| .print(e)).\n",
      "ctl.asl");
  EXPECT_TRUE(parsed.ok());
}

}  // namespace
}  // namespace teamd
