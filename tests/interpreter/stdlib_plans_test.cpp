// .add_plan and .remove_plan with sources, as Jason's PlanLibrary keeps them: an equal plan is
// stored once with every source on its label, and goes only when its last source is removed.
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

constexpr std::string_view count_g =
    ".relevant_plans({+!g}, L); .length(L, N); .print(N)";

TEST(StdlibPlans, AnEqualPlanAddedTwiceIsStoredOnceWithBothSources) {
  run_cases({
      {".add_plan({ @lbl +!g <- .print(hi) }, alice); "
       ".add_plan({ @lbl +!g <- .print(hi) }, self); " + std::string(count_g) + "; "
       ".relevant_plans({+!g}, _, [Label]); .print(Label)",
       {"1", "lbl[source(alice),source(self)]"}},
      // Unlabelled: the second add finds the equal plan, no second p__N plan.
      {".add_plan({ +!g <- .print(hi) }, alice); .add_plan({ +!g <- .print(hi) }, bob); " +
           std::string(count_g),
       {"1"}},
  });
}

TEST(StdlibPlans, RemovePlanTakesOffOneSourceAndThePlanGoesWithTheLast) {
  run_cases({
      {".add_plan({ @lbl +!g <- .print(hi) }, alice); "
       ".add_plan({ @lbl +!g <- .print(hi) }, self); "
       ".remove_plan(lbl, alice); " + std::string(count_g) + "; "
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
  });
}

TEST(StdlibPlans, ADifferentPlanUnderAnExistingLabelIsAnError) {
  run_cases({
      {".add_plan({ @lbl +!g <- .print(hi) }); .add_plan({ @lbl +!g <- .print(other) })",
       {"error internal_action: there already is a plan with label lbl[source(self)]"}},
  });
}

}  // namespace
}  // namespace teamd::testing
