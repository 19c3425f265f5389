// Problems whose cells to cover are fewer than their free cells (skip
// zones, swept cells): plans cover exactly what needs it, pass through the
// rest, and keep sub-areas disjoint and connected. Checked here by a
// checker of its own, not only by validate().
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/breadth_first.hpp"
#include "core/coverage/cover_only.hpp"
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

/// Skips a few random rectangles of the map and the cells a random walk
/// from each start has passed, the way a repair skips swept cells.
std::vector<bool> random_mask(const Problem& problem, std::mt19937& rng) {
  const Grid& grid = problem.grid();
  std::vector<bool> skip(static_cast<std::size_t>(grid.size()), false);
  std::uniform_int_distribution<int> row(0, grid.rows() - 1);
  std::uniform_int_distribution<int> col(0, grid.cols() - 1);
  for (int k = 0; k < 3; ++k) {
    const int r0 = row(rng);
    const int c0 = col(rng);
    const int r1 = std::min(grid.rows() - 1, r0 + row(rng) / 3);
    const int c1 = std::min(grid.cols() - 1, c0 + col(rng) / 3);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) skip[static_cast<std::size_t>(grid.index({r, c}))] = true;
    }
  }
  for (const Robot& robot : problem.robots()) {
    Cell at = robot.start;
    for (int s = 0; s < grid.size() / 8; ++s) {
      skip[static_cast<std::size_t>(grid.index(at))] = true;
      const Cell step = kSteps[static_cast<std::size_t>(rng() % 4)];
      const Cell next{at.row + step.row, at.col + step.col};
      if (grid.is_free(next)) at = next;
    }
  }
  return skip;
}

/// The rules of DESIGN.md for a problem with cells to cover, checked
/// without validate().
void expect_covers_exactly(const Problem& problem, const Plan& plan, const std::string& where) {
  const Grid& grid = problem.grid();
  std::vector<bool> covered(static_cast<std::size_t>(grid.size()), false);
  for (int r = 0; r < problem.robot_count(); ++r) {
    const auto& cells = plan.paths[static_cast<std::size_t>(r)].cells;
    ASSERT_FALSE(cells.empty()) << where;
    EXPECT_EQ(cells.front(), problem.robots()[static_cast<std::size_t>(r)].start) << where;
    for (std::size_t s = 0; s < cells.size(); ++s) {
      ASSERT_TRUE(grid.is_free(cells[s])) << where;
      EXPECT_EQ(plan.partition.owner_of(grid.index(cells[s])), r) << where << " robot " << r;
      if (s > 0) {
        EXPECT_EQ(std::abs(cells[s].row - cells[s - 1].row) + std::abs(cells[s].col - cells[s - 1].col), 1);
      }
      covered[static_cast<std::size_t>(grid.index(cells[s]))] = true;
    }
    // A path ends at a cell to cover, unless it has none and stays put.
    if (cells.size() > 1) {
      EXPECT_TRUE(problem.to_cover(grid.index(cells.back()))) << where;
    }
    // The sub-area is connected through its own cells and holds the start.
    BreadthFirst search(grid);
    const int start = problem.start_index(r);
    search.search(std::span(&start, 1), [&](int, int to) { return plan.partition.owner_of(to) == r; });
    for (int i = 0; i < grid.size(); ++i) {
      if (plan.partition.owner_of(i) == r) {
        EXPECT_TRUE(search.reached(i)) << where;
      }
    }
  }
  int to_cover = 0;
  for (int i = 0; i < grid.size(); ++i) {
    if (!problem.to_cover(i)) continue;
    ++to_cover;
    EXPECT_TRUE(covered[static_cast<std::size_t>(i)]) << where << " misses " << to_string(grid.cell(i));
  }
  EXPECT_EQ(plan.metrics.free_cells, to_cover) << where;
  EXPECT_GE(plan.metrics.llp, plan.metrics.lower_bound) << where;
}

TEST(CoverMask, GeneratedMapsWithSkippedCellsGiveValidPlans) {
  std::mt19937 rng(19);
  for (int k = 0; k < testing_support::property_map_count(60); ++k) {
    MapSpec spec;
    spec.rows = 6 + k % 23;
    spec.cols = 5 + (k * 7) % 29;
    spec.obstacle_share = 0.05 * (k % 5);
    spec.robots = 1 + k % 6;
    spec.seed = 1900 + static_cast<std::uint64_t>(k);
    const Problem full = generated_problem(spec);
    const Problem problem(full.grid(), full.robots(), random_mask(full, rng));
    for (const PartitionerKind kind : {PartitionerKind::kRpep, PartitionerKind::kVoronoi}) {
      for (const bool refine : {false, true}) {
        PlanOptions options;
        options.partitioner = kind;
        options.refine = refine;
        const std::string where = "map " + std::to_string(k) + " refine " + std::to_string(refine);
        Plan result;
        ASSERT_NO_THROW(result = plan(problem, options)) << where;
        ASSERT_TRUE(is_valid_plan(problem, result)) << where;
        expect_covers_exactly(problem, result, where);
        // The paths are cut down from the plan of every free cell: never longer.
        if (!refine) {
          EXPECT_LE(result.metrics.llp, plan(full, options).metrics.llp) << where;
        }
      }
    }
  }
}

TEST(CoverMask, AMaskThatSkipsNothingIsNoMask) {
  const Problem full =
      generated_problem({.rows = 20, .cols = 24, .obstacle_share = 0.2, .robots = 3, .seed = 5});
  std::vector<bool> none(static_cast<std::size_t>(full.grid().size()), false);
  const Problem masked(full.grid(), full.robots(), none);
  EXPECT_TRUE(masked.covers_every_free_cell());
  PlanOptions options;
  const Plan a = plan(full, options);
  const Plan b = plan(masked, options);
  EXPECT_EQ(a.partition.owner, b.partition.owner);
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t r = 0; r < a.paths.size(); ++r) EXPECT_EQ(a.paths[r].cells, b.paths[r].cells);
}

TEST(CoverMask, NothingToCoverKeepsEveryRobotAtItsStart) {
  const Problem drawn = drawn_problem("0...\n.##.\n...1\n");
  const Problem problem(drawn.grid(), drawn.robots(), std::vector<bool>(12, true));
  const Plan result = plan(problem, {});
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 1);
  EXPECT_EQ(result.metrics.lower_bound, 1);
  EXPECT_EQ(result.metrics.free_cells, 0);
  for (const auto& path : result.paths) EXPECT_EQ(path.cells.size(), 1U);
}

TEST(CoverMask, PathsPassThroughSkippedCellsToReachTheRest) {
  // The only cell to cover is at the far end of a corridor of skipped cells.
  const Problem drawn = drawn_problem("0......\n");
  std::vector<bool> skip(7, true);
  skip[6] = false;
  const Problem problem(drawn.grid(), drawn.robots(), skip);
  const Plan result = plan(problem, {});
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.llp, 7);
  EXPECT_EQ(result.metrics.lower_bound, 7);  // 1 + distance 6, through passable cells
  EXPECT_EQ(result.robots[0].area_cells, 1);
}

TEST(CoverMask, CutOffSkippedCellsNeedNoRobot) {
  // The right part is walled off but needs no cover: no error even when
  // unreachable cells are rejected.
  const Problem drawn = drawn_problem("0.#..\n..#..\n");
  std::vector<bool> skip(10, false);
  for (const int i : {3, 4, 8, 9}) skip[static_cast<std::size_t>(i)] = true;
  const Problem problem(drawn.grid(), drawn.robots(), skip);
  PlanOptions options;
  options.unreachable = UnreachablePolicy::kReject;
  const Plan result = plan(problem, options);
  ASSERT_TRUE(is_valid_plan(problem, result));
  EXPECT_EQ(result.metrics.unreachable_cells, 0);
  EXPECT_EQ(result.metrics.free_cells, 4);
}

TEST(CoverMask, CutOffCellsToCoverFollowThePolicy) {
  const Problem drawn = drawn_problem("0.#..\n..#..\n");
  std::vector<bool> skip(10, false);
  skip[3] = true;
  const Problem problem(drawn.grid(), drawn.robots(), skip);
  PlanOptions options;
  options.unreachable = UnreachablePolicy::kReject;
  EXPECT_THROW(plan(problem, options), UnreachableCells);
  options.unreachable = UnreachablePolicy::kIgnore;
  const Plan result = plan(problem, options);
  EXPECT_EQ(result.metrics.unreachable_cells, 3);
  EXPECT_EQ(result.metrics.free_cells, 4);
}

TEST(CoverMask, OnlyTheWaysToTheCellsToCoverAreNeeded) {
  // Rows 1-3 need no cover; the cells to cover of row 4 are joined to the
  // start's row by one shortest way, three cells down a column.
  const Problem drawn = drawn_problem("0....\n.....\n.....\n.....\n.....\n");
  std::vector<bool> skip(25, false);
  for (int i = 5; i < 20; ++i) skip[static_cast<std::size_t>(i)] = true;
  const Problem problem(drawn.grid(), drawn.robots(), skip);
  const std::vector<int> dropped = cells_not_needed(problem);
  ASSERT_EQ(dropped.size(), 12U);
  std::vector<int> kept;
  for (int i = 5; i < 20; ++i) {
    if (std::count(dropped.begin(), dropped.end(), i) == 0) kept.push_back(i);
  }
  ASSERT_EQ(kept.size(), 3U);
  EXPECT_EQ(kept[1] - kept[0], 5);
  EXPECT_EQ(kept[2] - kept[1], 5);
  const Plan result = plan(problem, {});
  ASSERT_TRUE(is_valid_plan(problem, result));
  // Row 0, the way down and row 4 at the least; back along a row at the most.
  EXPECT_GE(result.metrics.llp, 5 + 3 + 5);
  EXPECT_LE(result.metrics.llp, 5 + 4 + 3 + 5 + 4);
}

}  // namespace
}  // namespace gridsweep
