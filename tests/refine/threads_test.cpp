// options.threads: the refinement plans independent paths on several
// threads, and the plan must not depend on how many.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/planner.hpp"
#include "core/refine/parallel.hpp"
#include "core/refine/refine.hpp"
#include "tests/support/generated_maps.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep {
namespace {

using refine_detail::run_all;
using refine_detail::run_in_order;
using testing_support::generated_problem;
using testing_support::MapSpec;

/// Maps from small ones whose budget is ample (every start searched) to
/// ones where only the compact start is.
std::vector<MapSpec> maps() {
  return {MapSpec{.rows = 24, .cols = 24, .obstacle_share = 0.15, .robots = 5, .seed = 3},
          MapSpec{.rows = 40, .cols = 36, .obstacle_share = 0.25, .robots = 9, .seed = 8},
          MapSpec{.rows = 60, .cols = 60, .obstacle_share = 0.2, .robots = 16, .seed = 21},
          MapSpec{.rows = 90, .cols = 70, .obstacle_share = 0.1, .robots = 12, .seed = 5}};
}

std::string name_of(const MapSpec& spec) {
  return std::to_string(spec.rows) + "x" + std::to_string(spec.cols) + " seed " + std::to_string(spec.seed);
}

/// Every option set the refinement's phases answer to: the automatic
/// budget, a fixed one, and a turn cost.
std::vector<PlanOptions> option_sets() {
  std::vector<PlanOptions> out(3);
  out[1].refine_iterations = 600;
  out[2].turn_cost = 1.0;
  out[2].seed = 9;
  return out;
}

void expect_same_plan(const Plan& a, const Plan& b, const std::string& what) {
  EXPECT_EQ(a.partition.owner, b.partition.owner) << what;
  ASSERT_EQ(a.paths.size(), b.paths.size()) << what;
  for (std::size_t r = 0; r < a.paths.size(); ++r)
    EXPECT_EQ(a.paths[r].cells, b.paths[r].cells) << what << " robot " << r;
  EXPECT_EQ(a.metrics.refine_iterations_run, b.metrics.refine_iterations_run) << what;
  EXPECT_EQ(a.metrics.refine_stopped_by, b.metrics.refine_stopped_by) << what;
}

TEST(RefineThreads, EveryThreadCountGivesTheSamePlan) {
  for (const MapSpec& spec : maps()) {
    const Problem problem = generated_problem(spec);
    for (PlanOptions options : option_sets()) {
      options.threads = 1;
      const Plan one = plan(problem, options);
      EXPECT_TRUE(testing_support::is_valid_plan(problem, one)) << name_of(spec);
      for (int threads : {2, 4}) {
        options.threads = threads;
        expect_same_plan(one, plan(problem, options),
                         name_of(spec) + ", " + std::to_string(threads) + " threads");
      }
    }
  }
}

// Sub-areas of several hundred cells: a move's two paths are planned at
// once, and a donor's planned ahead is dropped when its receiver fails.
TEST(RefineThreads, MovesPricedOnTwoThreadsGiveTheSamePlan) {
  const Problem problem =
      generated_problem(MapSpec{.rows = 64, .cols = 64, .obstacle_share = 0.1, .robots = 4, .seed = 13});
  PlanOptions options;
  options.refine_iterations = 300;
  options.threads = 1;
  const Plan one = plan(problem, options);
  EXPECT_TRUE(testing_support::is_valid_plan(problem, one));
  options.threads = 2;
  expect_same_plan(one, plan(problem, options), "64x64, 2 threads");
}

TEST(RefineThreads, TheStatsDoNotDependOnTheThreadCount) {
  const Problem problem = generated_problem(maps()[2]);
  PlanOptions options;
  options.refine = false;
  const Plan before = plan(problem, options);
  options.refine = true;
  RefineStats one;
  refine(problem, before, options, Deadline{}, &one);
  options.threads = 3;
  RefineStats three;
  refine(problem, before, options, Deadline{}, &three);
  EXPECT_EQ(one.iterations, three.iterations);
  EXPECT_EQ(one.accepted, three.accepted);
  EXPECT_EQ(one.end_objective, three.end_objective);
  EXPECT_EQ(one.turns_straightened, three.turns_straightened);
}

TEST(RefineThreads, APassedDeadlineReturnsThePlanAsItCame) {
  const Problem problem = generated_problem(maps()[1]);
  PlanOptions options;
  options.refine = false;
  const Plan before = plan(problem, options);
  options.refine = true;
  options.threads = 4;
  RefineStats stats;
  const Plan after = refine(problem, before, options, Deadline(Deadline::Clock::now()), &stats);
  EXPECT_EQ(after.partition.owner, before.partition.owner);
  EXPECT_EQ(stats.iterations, 0);
}

TEST(RunInOrder, RunsEveryTaskOnce) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> runs(37);
    run_all(threads, 37, [&runs](int k) { runs[static_cast<std::size_t>(k)].fetch_add(1); });
    for (const std::atomic<int>& n : runs) EXPECT_EQ(n.load(), 1) << threads << " threads";
  }
}

TEST(RunInOrder, StartsNoTaskOnceStopped) {
  for (int threads : {1, 3}) {
    std::atomic<int> started{0};
    const int done = run_in_order(
        threads, 50, [&started](int) { started.fetch_add(1); }, [&started] { return started.load() >= 10; });
    // Each thread may take one task after the others' last one started.
    EXPECT_GE(done, 10);
    EXPECT_LE(started.load(), 10 + threads);
    EXPECT_EQ(done, started.load());
  }
  EXPECT_EQ(run_in_order(
                2, 8, [](int) {}, [] { return true; }),
            0);
}

TEST(RunInOrder, RethrowsTheFirstTasksException) {
  const auto throwing = [](int k) {
    if (k == 3 || k == 6) throw std::runtime_error("task " + std::to_string(k));
  };
  for (int threads : {1, 4}) {
    try {
      run_all(threads, 10, throwing);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "task 3") << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace gridsweep
