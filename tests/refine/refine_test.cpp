// The refinement stage (issue 7): every invariant of validate() holds after
// it, it never worsens the objective, a zero budget changes nothing, speeds
// move cells the right way, and a seed with an iteration budget fixes the
// plan.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "core/coverage/istc.hpp"
#include "core/metrics.hpp"
#include "core/planner.hpp"
#include "core/refine/refine.hpp"
#include "core/refine/straighten.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"
#include "tests/support/map_regions.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::numbered_robot_id;

/// A seeded random map: obstacles at the given density, then every free
/// cell outside the largest connected region blocked, so that all of it is
/// reachable; robots on distinct random free cells.
Problem generated(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int rows = std::uniform_int_distribution<int>(1, 26)(rng);
  const int cols = std::uniform_int_distribution<int>(1, 26)(rng);
  const double density = std::uniform_real_distribution<double>(0.0, 0.4)(rng);
  std::bernoulli_distribution obstacle(density);
  std::vector<bool> blocked(static_cast<std::size_t>(rows * cols));
  for (auto&& b : blocked) b = obstacle(rng);
  blocked[0] = false;
  const Grid raw(rows, cols, blocked);
  std::vector<int> free_cells = testing_support::largest_free_region(raw);
  Grid grid = testing_support::only_region(raw, free_cells);
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  const int most = std::min<int>(8, static_cast<int>(free_cells.size()));
  const int count = std::uniform_int_distribution<int>(1, most)(rng);
  std::vector<Robot> robots;
  for (int r = 0; r < count; ++r) {
    robots.push_back(Robot{numbered_robot_id(r), grid.cell(free_cells[static_cast<std::size_t>(r)])});
  }
  return Problem(std::move(grid), std::move(robots));
}

/// The refined objective: max over robots of (length + turn_cost * turns) / speed.
double objective(const Problem& problem, const Plan& plan, double turn_cost) {
  double worst = 0.0;
  for (int r = 0; r < problem.robot_count(); ++r) {
    const RobotFigures& f = plan.robots[static_cast<std::size_t>(r)];
    worst = std::max(worst,
                     (f.length + turn_cost * f.turns) / problem.robots()[static_cast<std::size_t>(r)].speed);
  }
  return worst;
}

PlanOptions unrefined() {
  PlanOptions options;
  options.refine = false;
  return options;
}

void expect_valid(const Problem& problem, const Plan& plan, const std::string& what) {
  EXPECT_TRUE(testing_support::is_valid_plan(problem, plan)) << what;
}

TEST(RefineGenerated, KeepsEveryInvariantAndNeverWorsensLlp) {
  int improved = 0;
  const int maps = testing_support::property_map_count(120);
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(maps); ++seed) {
    const Problem problem = generated(seed);
    const Plan before = plan(problem, unrefined());
    const Plan after = plan(problem, PlanOptions{});
    const std::string what = "seed " + std::to_string(seed);
    expect_valid(problem, after, what);
    EXPECT_LE(after.metrics.llp, before.metrics.llp) << what;
    improved += after.metrics.llp < before.metrics.llp ? 1 : 0;
  }
  // The stage must do something on such maps, not merely leave them be
  // (more than 20 of the full 120).
  EXPECT_GT(improved, maps / 6);
}

TEST(RefineGenerated, NeverWorsensTheObjectiveWithTurnCostsAndSpeeds) {
  for (std::uint64_t seed = 500; seed < 540; ++seed) {
    const Problem base = generated(seed);
    std::vector<Robot> robots = base.robots();
    std::mt19937_64 rng(seed);
    for (Robot& robot : robots) robot.speed = std::uniform_real_distribution<double>(0.5, 3.0)(rng);
    const Problem problem(base.grid(), robots);
    for (double turn_cost : {0.0, 1.0, 2.5}) {
      PlanOptions off = unrefined();
      off.turn_cost = turn_cost;
      PlanOptions on;
      on.turn_cost = turn_cost;
      const Plan before = plan(problem, off);
      const Plan after = plan(problem, on);
      const std::string what = "seed " + std::to_string(seed) + ", turn cost " + std::to_string(turn_cost);
      expect_valid(problem, after, what);
      EXPECT_LE(objective(problem, after, turn_cost), objective(problem, before, turn_cost) + 1e-9) << what;
    }
  }
}

TEST(RefineBudget, AnExpiredDeadlineReturnsThePlanAsItCame) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem problem = generated(seed);
    const Plan before = plan(problem, unrefined());
    RefineStats stats;
    const Deadline expired(Deadline::Clock::now() - std::chrono::milliseconds(1));
    const Plan after = refine(problem, before, PlanOptions{}, expired, &stats);
    EXPECT_EQ(after.partition.owner, before.partition.owner);
    ASSERT_EQ(after.paths.size(), before.paths.size());
    for (std::size_t r = 0; r < after.paths.size(); ++r)
      EXPECT_EQ(after.paths[r].cells, before.paths[r].cells);
    EXPECT_EQ(stats.iterations, 0);
    EXPECT_EQ(stats.stopped_by, RefineStop::kDeadline);
  }
}

TEST(RefineBudget, RefineOffGivesThePapersPlan) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem problem = generated(seed);
    const Plan off = plan(problem, unrefined());
    EXPECT_EQ(off.timings.refine_ms, 0.0);
    for (int r = 0; r < problem.robot_count(); ++r) {
      const SubArea area{off.partition.cells_of(r), problem.start_index(r)};
      const CoveragePath istc = plan_istc(problem.grid(), area, {off.options.supplemental_paths}, Deadline{});
      EXPECT_EQ(off.paths[static_cast<std::size_t>(r)].cells, istc.cells)
          << "seed " << seed << " robot " << r;
    }
  }
}

TEST(RefineStraighten, LeavesNoRewiringThatSavesTurns) {
  int straightened = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Problem problem = generated(seed);
    RefineStats stats;
    const Plan after = refine(problem, plan(problem, unrefined()), PlanOptions{}, Deadline{}, &stats);
    EXPECT_GE(stats.turns_straightened, 0);
    straightened += stats.turns_straightened;
    for (const CoveragePath& path : after.paths) {
      CoveragePath again = path;
      EXPECT_EQ(refine_detail::straighten(again, std::int64_t{1} << 40).moves, 0) << "seed " << seed;
    }
  }
  EXPECT_GT(straightened, 0);
}

TEST(RefineBudget, IterationsStayWithinTheBudget) {
  const Problem problem = generated(7);
  const Plan before = plan(problem, unrefined());
  for (int budget : {1, 5, 40}) {
    PlanOptions options;
    options.refine_iterations = budget;
    RefineStats stats;
    refine(problem, before, options, Deadline{}, &stats);
    EXPECT_LE(stats.iterations, budget);
    EXPECT_EQ(stats.stopped_by, RefineStop::kIterationBudget) << budget;
  }
}

TEST(RefineBudget, ThePlansMetricsSayWhatEndedTheRefinement) {
  const Problem problem = generated(7);
  const Plan refined = plan(problem, PlanOptions{});
  ASSERT_TRUE(refined.metrics.refine_stopped_by.has_value());
  EXPECT_GT(refined.metrics.refine_iterations_run, 0);
  PlanOptions small;
  small.refine_iterations = 5;
  EXPECT_EQ(plan(problem, small).metrics.refine_stopped_by, RefineStop::kIterationBudget);
  EXPECT_EQ(plan(problem, small).metrics.refine_iterations_run, 5);
  EXPECT_FALSE(plan(problem, unrefined()).metrics.refine_stopped_by.has_value());
}

// A budget too small to search more than one start makes the compact split
// the first plan (no partitioner run whose plan would only be a fallback);
// the plan keeps every invariant. An ample budget keeps the partitioner's.
TEST(RefineStarts, ASmallBudgetStartsFromTheCompactSplit) {
  const int maps = testing_support::property_map_count(40);
  for (int seed = 1; seed <= maps; ++seed) {
    const Problem problem = generated(static_cast<std::uint64_t>(seed));
    PlanOptions tight;
    tight.refine_iterations = 2 * problem.robot_count();
    // The refinement's start is what is looked at, so the plan is asked
    // in spanning trees (lanes have no refinement start).
    tight.pattern = Pattern::kSpanningTree;
    ASSERT_FALSE(refine_searches_partition(problem, tight));
    const Plan planned = plan(problem, tight);
    expect_valid(problem, planned, "seed " + std::to_string(seed));
    EXPECT_TRUE(planned.metrics.compact_first) << "seed " << seed;
  }
  const Problem small = generated(7);
  ASSERT_TRUE(refine_searches_partition(small, PlanOptions{}));
  EXPECT_FALSE(plan(small, PlanOptions{}).metrics.compact_first);
  EXPECT_FALSE(plan(small, unrefined()).metrics.compact_first);
}

TEST(RefineDeterminism, SameSeedAndIterationBudgetGiveTheSamePlan) {
  for (std::uint64_t seed : {3U, 11U, 42U, 77U}) {
    const Problem problem = generated(seed);
    PlanOptions options;
    options.refine_iterations = 300;
    options.seed = seed;
    const Plan first = plan(problem, options);
    const Plan second = plan(problem, options);
    EXPECT_EQ(first.partition.owner, second.partition.owner) << "seed " << seed;
    for (std::size_t r = 0; r < first.paths.size(); ++r) {
      EXPECT_EQ(first.paths[r].cells, second.paths[r].cells) << "seed " << seed << " robot " << r;
    }
  }
}

TEST(RefineSpeeds, AFasterRobotTakesMoreCells) {
  const std::string map = R"(
....................
....................
....................
....................
....0..........1....
....................
....................
....................
)";
  const Problem equal = drawn_problem(map);
  std::vector<Robot> robots = equal.robots();
  robots[0].speed = 2.0;
  const Problem faster(equal.grid(), robots);
  const Plan even = plan(equal, PlanOptions{});
  const Plan uneven = plan(faster, PlanOptions{});
  expect_valid(faster, uneven, "two speeds");
  EXPECT_GT(uneven.robots[0].area_cells, even.robots[0].area_cells);
  EXPECT_LT(uneven.robots[1].area_cells, even.robots[1].area_cells);
  // Twice the speed: robot 0 should end up with well over half the map.
  EXPECT_GT(uneven.robots[0].area_cells, uneven.robots[1].area_cells * 3 / 2);
}

TEST(RefineSpeeds, ASlowerRobotTakesFewerCells) {
  const Problem equal = drawn_problem(R"(
0.........
..........
..........
..........
..........
..........
..........
.........1
)");
  std::vector<Robot> robots = equal.robots();
  robots[1].speed = 0.5;
  const Problem slower(equal.grid(), robots);
  const Plan even = plan(equal, PlanOptions{});
  const Plan uneven = plan(slower, PlanOptions{});
  expect_valid(slower, uneven, "slow robot");
  EXPECT_LT(uneven.robots[1].area_cells, even.robots[1].area_cells);
}

struct EdgeCase {
  const char* name;
  const char* map;
};

class RefineEdgeCases : public ::testing::TestWithParam<EdgeCase> {};

TEST_P(RefineEdgeCases, ValidAndNoWorse) {
  const Problem problem = drawn_problem(GetParam().map);
  const Plan before = plan(problem, unrefined());
  const Plan after = plan(problem, PlanOptions{});
  expect_valid(problem, after, GetParam().name);
  EXPECT_LE(after.metrics.llp, before.metrics.llp);
  EXPECT_GE(after.metrics.llp, after.metrics.lower_bound);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, RefineEdgeCases,
    ::testing::Values(EdgeCase{"one_cell", "0\n"}, EdgeCase{"single_row", "...0.........1..\n"},
                      EdgeCase{"single_column", ".\n0\n.\n.\n.\n1\n.\n"},
                      EdgeCase{"a_robot_per_cell", "01\n23\n"},
                      EdgeCase{"robots_side_by_side", "......\n..01..\n..23..\n......\n"},
                      EdgeCase{"corridor_with_rooms", "....#....\n.0..#..1.\n.........\n....#....\n"},
                      EdgeCase{"comb", "0.......\n.#.#.#.#\n.#.#.#.#\n.#.#.#.1\n"},
                      EdgeCase{"odd_square", ".....\n.0...\n.....\n...1.\n.....\n"}),
    [](const ::testing::TestParamInfo<EdgeCase>& edge) { return std::string(edge.param.name); });

TEST(RefineQuality, OpenSquaresComeOutOptimal) {
  // A 16x16 room with four robots in its quadrants: four 8x8 blocks of whole
  // mega-cells would cover it with paths of 64 cells; the search must come
  // within a few cells of that.
  std::string map;
  for (int r = 0; r < 16; ++r) {
    std::string row(16, '.');
    if (r == 3) row[3] = '0', row[12] = '1';
    if (r == 12) row[3] = '2', row[12] = '3';
    map += row + "\n";
  }
  const Problem problem = drawn_problem(map);
  const Plan after = plan(problem, PlanOptions{});
  expect_valid(problem, after, "open square");
  EXPECT_LE(after.metrics.llp, after.metrics.lower_bound + after.metrics.lower_bound / 20);
}

}  // namespace
}  // namespace gridsweep
