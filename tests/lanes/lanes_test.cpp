// Plans in lanes through plan(): every rule of validate() on generated
// maps under options.pattern lanes and auto, auto never worse than
// spanning trees, determinism, and hand-made cases whose best plan is
// known.
#include <gtest/gtest.h>

#include <random>

#include "core/lanes/lanes.hpp"
#include "core/metrics.hpp"
#include "core/planner.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"
#include "tests/support/generated_maps.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::generated_problem;
using testing_support::is_valid_plan;
using testing_support::MapSpec;

MapSpec spec_for(int k) { return testing_support::varied_spec(k, 3000); }

PlanOptions with(Pattern pattern, double turn_cost) {
  PlanOptions options;
  options.pattern = pattern;
  options.turn_cost = turn_cost;
  return options;
}

/// The same problem with a random rectangle of cells that need no cover.
Problem with_skipped_rectangle(const Problem& problem, std::uint64_t seed) {
  const Grid& grid = problem.grid();
  std::mt19937_64 rng(seed);
  std::vector<bool> skip(static_cast<std::size_t>(grid.size()), false);
  const int r0 = static_cast<int>(rng() % static_cast<unsigned>(grid.rows()));
  const int c0 = static_cast<int>(rng() % static_cast<unsigned>(grid.cols()));
  for (int r = r0; r < std::min(grid.rows(), r0 + 1 + grid.rows() / 3); ++r) {
    for (int c = c0; c < std::min(grid.cols(), c0 + 1 + grid.cols() / 3); ++c)
      skip[static_cast<std::size_t>(grid.index({r, c}))] = true;
  }
  return Problem(grid, problem.robots(), skip);
}

TEST(LanesProperties, PlansObeyEveryRuleOn200Maps) {
  for (int k = 0; k < testing_support::property_map_count(200); ++k) {
    const Problem problem = generated_problem(spec_for(k));
    for (const double turn_cost : {0.0, 3.0}) {
      Plan result;
      ASSERT_NO_THROW(result = plan(problem, with(Pattern::kLanes, turn_cost))) << "map " << k;
      ASSERT_TRUE(is_valid_plan(problem, result)) << "map " << k << " turn cost " << turn_cost;
      EXPECT_EQ(result.pattern, Pattern::kLanes);
      EXPECT_GE(result.metrics.llp, result.metrics.lower_bound) << "map " << k;
    }
  }
}

TEST(LanesProperties, PlansOfCellsToCoverObeyEveryRuleOn60Maps) {
  for (int k = 0; k < testing_support::property_map_count(60); ++k) {
    const Problem problem = with_skipped_rectangle(generated_problem(spec_for(k * 3 + 1)), 7 + k);
    Plan result;
    ASSERT_NO_THROW(result = plan(problem, with(Pattern::kLanes, 2.0))) << "map " << k;
    ASSERT_TRUE(is_valid_plan(problem, result)) << "map " << k;
  }
}

TEST(LanesProperties, AutoIsValidAndNeverFinishesLaterThanSpanningTreesOn60Maps) {
  for (int k = 0; k < testing_support::property_map_count(60); ++k) {
    const Problem problem = generated_problem(spec_for(k * 3 + 2));
    for (const double turn_cost : {0.0, 3.0}) {
      const Plan tree = plan(problem, with(Pattern::kSpanningTree, turn_cost));
      const Plan chosen = plan(problem, with(Pattern::kAuto, turn_cost));
      ASSERT_TRUE(is_valid_plan(problem, chosen)) << "map " << k;
      const double tree_time = lanes::finish_time(problem, tree.paths, turn_cost);
      const double chosen_time = lanes::finish_time(problem, chosen.paths, turn_cost);
      EXPECT_LE(chosen_time, tree_time) << "map " << k << " turn cost " << turn_cost;
      // At turn cost 0 auto weighs no lanes: today's plan, as today.
      if (turn_cost == 0.0) {
        EXPECT_EQ(chosen.pattern, Pattern::kSpanningTree) << "map " << k;
      }
      if (chosen.pattern == Pattern::kSpanningTree) {
        // A tie keeps today's plan itself.
        EXPECT_EQ(chosen.partition.owner, tree.partition.owner) << "map " << k;
      } else {
        EXPECT_LT(chosen_time, tree_time) << "map " << k;
      }
    }
  }
}

TEST(LanesProperties, SameInputGivesSamePlan) {
  for (int k = 0; k < 40; ++k) {
    const Problem problem = generated_problem(spec_for(k * 5));
    const Plan a = plan(problem, with(Pattern::kLanes, 1.5));
    const Plan b = plan(problem, with(Pattern::kLanes, 1.5));
    ASSERT_EQ(a.partition.owner, b.partition.owner) << "map " << k;
    for (std::size_t r = 0; r < a.paths.size(); ++r)
      ASSERT_EQ(a.paths[r].cells, b.paths[r].cells) << "map " << k;
  }
}

TEST(LanesCases, EmptyRectangleGivesExactlyItsBoustrophedonTurns) {
  // 4 lanes of 10 along rows: 3 joins of two turns each, no cell twice.
  const Problem problem = drawn_problem(R"(
0.........
..........
..........
..........
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 0.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 40);
  EXPECT_EQ(result.metrics.tpt, 2 * (4 - 1));
}

TEST(LanesCases, TallRectangleIsSweptAlongItsColumns) {
  const Problem problem = drawn_problem(R"(
...
...
...
...
...
...
..0
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 1.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 21);
  EXPECT_EQ(result.metrics.tpt, 2 * (3 - 1));
}

TEST(LanesCases, OneWideCorridorGoesToItsNearerEndFirst) {
  // From column 4: 4 steps to the left end, then 11 to the right one.
  const Problem problem = drawn_problem(R"(
....0.......
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 1.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 1 + 4 + 11);
  EXPECT_EQ(result.metrics.tpt, 2);
}

TEST(LanesCases, BentCorridorIsOneWalk) {
  const Problem problem = drawn_problem(R"(
0....
####.
####.
####.
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 1.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 8);
  EXPECT_EQ(result.metrics.tpt, 1);
}

TEST(LanesCases, AsManyRobotsAsLanesGiveEachItsLaneWithoutATurn) {
  const Problem problem = drawn_problem(R"(
0.........
1.........
2.........
3.........
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 2.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 10);
  EXPECT_EQ(result.metrics.tpt, 0);
  for (const RobotFigures& f : result.robots) EXPECT_EQ(f.length, 10);
}

TEST(LanesCases, TwoRobotsOnOneLaneShareIt) {
  const Problem problem = drawn_problem(R"(
.0.......1..
)");
  const Plan result = plan(problem, with(Pattern::kLanes, 0.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_LE(result.metrics.llp, 8);
}

TEST(LanesCases, OneRobotOnAnOpenMapTurnsOnlyAtLaneEnds) {
  MapSpec spec;
  spec.rows = 16;
  spec.cols = 24;
  spec.obstacle_share = 0.0;
  spec.robots = 1;
  const Problem problem = generated_problem(spec);
  const Plan result = plan(problem, with(Pattern::kLanes, 3.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  // 16 lanes of 24: 30 turns to join them, and a few on the way from the
  // start to the first lane's end.
  EXPECT_LE(result.metrics.tpt, 2 * (16 - 1) + 4);
  EXPECT_LE(result.metrics.llp, 16 * 24 + 16 + 24);
}

TEST(LanesCases, AFasterRobotGetsTheLargerShare) {
  const Grid grid = Grid::from_ascii(std::vector<std::string>(8, std::string(20, '.')));
  const Problem problem(grid, {{"slow", {0, 0}, 1.0}, {"fast", {7, 19}, 2.0}});
  const Plan result = plan(problem, with(Pattern::kLanes, 1.0));
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_GT(result.robots[1].area_cells, result.robots[0].area_cells);
  // Balanced by time: within half again of the even split (160 cells at 3 cells a unit of time together).
  EXPECT_LE(lanes::finish_time(problem, result.paths, 1.0), 160.0 / 3.0 * 1.5);
}

TEST(LanesCases, AutoAtTurnCostZeroKeepsTodaysPlanOnATie) {
  const Problem problem = drawn_problem(R"(
0.........
..........
..........
..........
)");
  const Plan tree = plan(problem, with(Pattern::kSpanningTree, 0.0));
  const Plan chosen = plan(problem, with(Pattern::kAuto, 0.0));
  // Both cover the 40 cells without a revisit: the tie keeps spanning trees.
  ASSERT_EQ(tree.metrics.llp, 40);
  EXPECT_EQ(chosen.pattern, Pattern::kSpanningTree);
  EXPECT_EQ(chosen.paths[0].cells, tree.paths[0].cells);
}

TEST(LanesCases, AutoKeepsThePlanOfThePatternItNames) {
  // On an open map at a heavy turn cost, whichever wins is that pattern's plan unchanged.
  MapSpec spec;
  spec.rows = 32;
  spec.cols = 32;
  spec.obstacle_share = 0.0;
  spec.robots = 4;
  const Problem problem = generated_problem(spec);
  const Plan chosen = plan(problem, with(Pattern::kAuto, 3.0));
  ASSERT_TRUE(is_valid_plan(problem, chosen));
  ASSERT_NE(chosen.pattern, Pattern::kAuto);
  const Plan alone = plan(problem, with(chosen.pattern, 3.0));
  EXPECT_EQ(chosen.partition.owner, alone.partition.owner);
  for (std::size_t r = 0; r < chosen.paths.size(); ++r)
    EXPECT_EQ(chosen.paths[r].cells, alone.paths[r].cells);
}

}  // namespace
}  // namespace gridsweep
