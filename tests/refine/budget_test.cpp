// Budget: how many iterations the refinement gets and how it shares them.
#include "core/refine/budget.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using refine_detail::Budget;
using testing_support::drawn_problem;

const Problem& two_robots() {
  static const Problem kProblem = drawn_problem(R"(
0.......
........
........
.......1
)");
  return kProblem;
}

TEST(Budget, TakesTheRequestsIterationsOrOneFromTheProblemAlone) {
  PlanOptions options;
  options.refine_iterations = 500;
  EXPECT_EQ(Budget(two_robots(), options, Deadline()).shares().total, 500);
  options.refine_iterations = 0;
  const int automatic = Budget(two_robots(), options, Deadline()).shares().total;
  EXPECT_GT(automatic, 0);
  options.seed = 99;
  options.time_limit_ms = 1000;
  EXPECT_EQ(Budget(two_robots(), options, Deadline()).shares().total, automatic) << "never depends on time";
}

TEST(Budget, KeepsAShareForTheFinishingPasses) {
  PlanOptions options;
  for (const int total : {8, 100, 1000, 100000}) {
    options.refine_iterations = total;
    const auto shares = Budget(two_robots(), options, Deadline()).shares();
    EXPECT_LT(shares.searches, total) << total;
    EXPECT_GE(shares.searches, total - total / 4) << total;
    EXPECT_LE(shares.per_start, shares.searches) << total;
  }
}

TEST(Budget, APhaseStopsAtItsCapOrTheTotal) {
  PlanOptions options;
  options.refine_iterations = 10;
  Budget budget(two_robots(), options, Deadline());
  const int cap = budget.cap_after(3);
  budget.spend(2);
  EXPECT_FALSE(budget.over(cap));
  budget.spend();
  EXPECT_TRUE(budget.over(cap));
  EXPECT_FALSE(budget.over());
  EXPECT_TRUE(budget.affords(7));
  EXPECT_FALSE(budget.affords(8));
  budget.spend(7);
  EXPECT_TRUE(budget.over());
  EXPECT_FALSE(budget.stopped_by_time());
}

TEST(Budget, APassedDeadlineStopsEveryPhaseAndIsRemembered) {
  PlanOptions options;
  options.refine_iterations = 10;
  Budget budget(two_robots(), options, Deadline(Deadline::Clock::now() - std::chrono::seconds(1)));
  EXPECT_TRUE(budget.over());
  EXPECT_TRUE(budget.stopped_by_time());
  EXPECT_EQ(budget.time_stop(), RefineStop::kDeadline);
}

TEST(Budget, TellsItsOwnTimeLimitFromTheDeadline) {
  PlanOptions options;
  options.time_limit_ms = 1;
  Budget budget(two_robots(), options, Deadline());
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(budget.over());
  EXPECT_EQ(budget.time_stop(), RefineStop::kTimeLimit);
}

}  // namespace
}  // namespace gridsweep
