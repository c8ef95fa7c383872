// .add_plan and .remove_plan with sources, as Jason's PlanLibrary keeps them: an equal plan is
// stored once with every source on its label, and goes only when its last source is removed.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

constexpr std::string_view count_g = ".relevant_plans({+!g}, L); .length(L, N); .print(N)";

TEST(StdlibPlans, AnEqualPlanAddedTwiceIsStoredOnceWithBothSources) {
  EXPECT_EQ(
      mismatched_cases({
          {".add_plan({ @lbl +!g <- .print(hi) }, alice); "
           ".add_plan({ @lbl +!g <- .print(hi) }, self); " +
               std::string(count_g) +
               "; "
               ".relevant_plans({+!g}, _, [Label]); .print(Label)",
           {"1", "lbl[source(alice),source(self)]"}},
          // Unlabelled: the second add finds the equal plan, no second p__N plan.
          {".add_plan({ +!g <- .print(hi) }, alice); .add_plan({ +!g <- .print(hi) }, bob); " +
               std::string(count_g),
           {"1"}},
      }),
      "");
}

TEST(StdlibPlans, RemovePlanTakesOffOneSourceAndThePlanGoesWithTheLast) {
  EXPECT_EQ(
      mismatched_cases({
          {".add_plan({ @lbl +!g <- .print(hi) }, alice); "
           ".add_plan({ @lbl +!g <- .print(hi) }, self); "
           ".remove_plan(lbl, alice); " +
               std::string(count_g) +
               "; "
               ".relevant_plans({+!g}, _, [Label]); .print(Label); "
               ".remove_plan(lbl); .relevant_plans({+!g}, L2); .length(L2, N2); .print(N2)",
           {"1", "lbl[source(self)]", "0"}},
          // A source the plan does not have removes nothing.
          {".add_plan({ @lbl +!g <- .print(hi) }, alice); .remove_plan(lbl, bob); " +
               std::string(count_g),
           {"1"}},
          // A plan of the agent's own source (source(self)) is removed by .remove_plan(L).
          {".add_plan({ @lbl +!g <- .print(hi) }); .remove_plan(lbl); " + std::string(count_g),
           {"0"}},
      }),
      "");
}

TEST(StdlibPlans, ADifferentPlanUnderAnExistingLabelIsAnError) {
  EXPECT_EQ(mismatched_cases({
                {".add_plan({ @lbl +!g <- .print(hi) }); .add_plan({ @lbl +!g <- .print(other) })",
                 {"error internal_action: there already is a plan with label lbl[source(self)]"}},
            }),
            "");
}

TEST(StdlibPlans, PlanLabelGivesThePlanAsATerm) {
  EXPECT_EQ(mismatched_cases({
                {".add_plan({ @lbl +!g(X) <- .print(X) }); .plan_label(P, lbl); .print(P)",
                 {"{ @lbl[source(self)] +!g(_2) <- .print(_2) }"}},
                {".plan_label(P, nothing_here)", {"error ia_failed: "}},
            }),
            "");
}

TEST(StdlibPlans, ListPlansPrintsThePlansOfATrigger) {
  const auto lines = lines_printed_by(
      "!t.\n+!t <- .list_plans({+!g(_)}).\n@a +!g(1) <- .print(one).\n@b +!g(N) <- .print(N).\n"
      "@c +!h <- true.\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("@a"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("@b"), std::string::npos) << lines[1];
}

TEST(StdlibTypes, NumberStructureLiteralList) {
  EXPECT_EQ(mismatched_cases({
                {"if (.number(3) & .number(-2.5)) { .print(yes) }; if (not .number(a) & not "
                 ".number(\"3\")) { .print(no) }",
                 {"yes", "no"}},
                {"if (.structure(f(x)) & .structure([a])) { .print(yes) }; if (not .structure(3)) "
                 "{ .print(no) }",
                 {"yes", "no"}},
                {"if (.literal(p) & .literal(~p(1)[a])) { .print(yes) }; if (not .literal(3) & not "
                 ".literal(\"s\")) { .print(no) }",
                 {"yes", "no"}},
                {"if (.list([]) & .list([a|_])) { .print(yes) }; if (not .list(a) & not "
                 ".list(f([]))) { .print(no) }",
                 {"yes", "no"}},
                {".perceive; .print(perceived)", {"perceived"}},
            }),
            "");
}

}  // namespace
}  // namespace teamd::testing
