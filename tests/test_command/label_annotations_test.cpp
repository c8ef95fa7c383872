// A label of annotations only (`@[atomic, test]`, how Jason's test plans are labelled) gets
// a generated name and keeps its annotations; `teamd test` finds its tests by them.
#include <gtest/gtest.h>

#include "interpreter/agent_fixture.h"

namespace teamd::testing {
namespace {

// Jason 3.3.2 prints the same two lines for this program.
TEST(LabelAnnotations, AnUnnamedLabelKeepsItsAnnotations) {
  auto r = run_program(
      "!s.\n"
      "@[atomic, test] +!t <- true.\n"
      "@[test] +!u <- true.\n"
      "+!s <- .relevant_plans({+!t}, _, [L]); .print(L); .relevant_plans({+!u}, _, [M]); "
      ".print(M).\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output(),
            "[ag] p__1[atomic,source(self),test,url(\"file:ag.asl\")]\n"
            "[ag] p__2[source(self),test,url(\"file:ag.asl\")]\n");
}

}  // namespace
}  // namespace teamd::testing
