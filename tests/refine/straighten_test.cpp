// straighten: rewirings at 2x2 squares that take turns out of a path and
// keep its length, its start and the cells it visits.
#include "core/refine/straighten.hpp"

#include <array>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/metrics.hpp"
#include "core/refine/area_path.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::PathEffort;
using refine_detail::PathVariant;
using refine_detail::straighten;

CoveragePath path_of(std::initializer_list<Cell> cells) { return CoveragePath{std::vector<Cell>(cells)}; }

std::map<Cell, int> visits(const CoveragePath& path) {
  std::map<Cell, int> count;
  for (const Cell c : path.cells) ++count[c];
  return count;
}

::testing::AssertionResult is_rewiring_of(const CoveragePath& after, const CoveragePath& before) {
  if (after.cells.size() != before.cells.size()) return ::testing::AssertionFailure() << "length changed";
  if (after.cells.front() != before.cells.front()) return ::testing::AssertionFailure() << "start changed";
  if (visits(after) != visits(before)) return ::testing::AssertionFailure() << "visits changed";
  for (std::size_t k = 1; k < after.cells.size(); ++k) {
    const Cell a = after.cells[k - 1];
    const Cell b = after.cells[k];
    if (std::abs(a.row - b.row) + std::abs(a.col - b.col) != 1) {
      return ::testing::AssertionFailure()
             << "step " << k << " from " << to_string(a) << " to " << to_string(b);
    }
  }
  return ::testing::AssertionSuccess();
}

/// A depth-first walk over the largest region of a seeded random grid,
/// stepping back over cells it has seen: revisits and reversals galore.
CoveragePath depth_first_walk(std::uint64_t seed, int rows, int cols, int blocked) {
  std::mt19937_64 rng(seed);
  const Grid grid = testing_support::random_obstacle_grid(rng, rows, cols, blocked);
  const std::vector<int> region = testing_support::largest_free_region(grid);
  std::vector<bool> seen(static_cast<std::size_t>(grid.size()), false);
  std::vector<int> stack{region[static_cast<std::size_t>(rng() % region.size())]};
  seen[static_cast<std::size_t>(stack.back())] = true;
  CoveragePath walk{{grid.cell(stack.back())}};
  std::size_t left = region.size() - 1;
  while (left > 0) {
    std::array<int, 4> next{};
    const int n = grid.free_neighbours(stack.back(), next);
    std::vector<int> fresh;
    for (int k = 0; k < n; ++k) {
      if (!seen[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])])
        fresh.push_back(next[static_cast<std::size_t>(k)]);
    }
    if (fresh.empty()) {
      stack.pop_back();
    } else {
      const int to = fresh[static_cast<std::size_t>(rng() % fresh.size())];
      seen[static_cast<std::size_t>(to)] = true;
      stack.push_back(to);
      --left;
    }
    walk.cells.push_back(grid.cell(stack.back()));
  }
  return walk;
}

/// The refinement's own kind of path: the best candidate for the largest
/// region of a seeded random grid.
CoveragePath planned_path(std::uint64_t seed, int rows, int cols, int blocked) {
  const auto a = testing_support::random_area(seed, rows, cols, blocked);
  return refine_detail::plan_area_path(
             {.grid = a.grid,
              .cells = a.cells,
              .start = a.start,
              .effort = PathEffort{{-1, -1, PathVariant::Kind::kAny}, seed % 2 == 0}})
      .path;
}

TEST(Straighten, LaysALoopBackInAfterThePathsEnd) {
  // Down, right, up, right, down: four turns. Cutting the loop
  // [1, 0] -> [1, 1] off at the square of columns 0-1 and walking it after
  // [1, 2] leaves right, right, down, left, left: two.
  CoveragePath path = path_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {1, 2}});
  const CoveragePath before = path;
  const auto done = straighten(path, 1000);
  EXPECT_TRUE(is_rewiring_of(path, before));
  EXPECT_EQ(count_turns(path), 2);
  EXPECT_EQ(done.turns_removed, 2);
  EXPECT_GE(done.moves, 1);
}

TEST(Straighten, TurnsAZigzagIntoAU) {
  // A zigzag over a 3x2 block turns four times; a U from the same start
  // turns twice.
  CoveragePath path = path_of({{0, 0}, {0, 1}, {1, 1}, {1, 0}, {2, 0}, {2, 1}});
  const CoveragePath before = path;
  const int turns = count_turns(path);
  const auto done = straighten(path, 1000);
  EXPECT_TRUE(is_rewiring_of(path, before));
  EXPECT_EQ(count_turns(path), turns - done.turns_removed);
  EXPECT_LE(count_turns(path), 2);
}

TEST(Straighten, LeavesPathsWithoutFacingStepsAlone) {
  for (CoveragePath path : {path_of({{0, 0}}), path_of({{0, 0}, {0, 1}}), path_of({{0, 0}, {0, 1}, {0, 0}}),
                            path_of({{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {2, 1}}),
                            path_of({{3, 3}, {3, 4}, {3, 5}, {3, 4}, {3, 3}, {3, 2}})}) {
    const CoveragePath before = path;
    const auto done = straighten(path, 1000);
    EXPECT_EQ(path.cells, before.cells);
    EXPECT_EQ(done.moves, 0);
    EXPECT_EQ(done.turns_removed, 0);
  }
}

TEST(Straighten, WeighsNothingOnANoBudget) {
  CoveragePath path = path_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {1, 2}});
  const CoveragePath before = path;
  const auto done = straighten(path, 0);
  EXPECT_EQ(path.cells, before.cells);
  EXPECT_EQ(done.evaluations, 0);
}

TEST(Straighten, KeepsLengthStartAndVisitsAndReportsTheTurnsItRemoved) {
  int removed = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int rows = 4 + static_cast<int>(seed % 13);
    const int cols = 4 + static_cast<int>(seed % 11);
    const int blocked = static_cast<int>(seed % 35);
    for (const CoveragePath& before :
         {planned_path(seed, rows, cols, blocked), depth_first_walk(seed, rows, cols, blocked)}) {
      CoveragePath path = before;
      const auto done = straighten(path, 64 * static_cast<std::int64_t>(path.cells.size()));
      const std::string label = "seed " + std::to_string(seed);
      EXPECT_TRUE(is_rewiring_of(path, before)) << label;
      EXPECT_GE(done.turns_removed, 0) << label;
      EXPECT_EQ(count_turns(path), count_turns(before) - done.turns_removed) << label;
      EXPECT_EQ(done.moves == 0, path.cells == before.cells) << label;
      removed += done.turns_removed;
      // Same path, same result.
      CoveragePath again = before;
      straighten(again, 64 * static_cast<std::int64_t>(again.cells.size()));
      EXPECT_EQ(again.cells, path.cells) << label;
    }
  }
  EXPECT_GT(removed, 0);  // the generated paths leave it work to do
}

TEST(Straighten, FindsNothingMoreInAPathItStraightened) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CoveragePath path = depth_first_walk(seed, 12, 12, 15);
    straighten(path, 1 << 30);
    const CoveragePath once = path;
    const auto done = straighten(path, 1 << 30);
    EXPECT_EQ(done.moves, 0) << "seed " << seed;
    EXPECT_EQ(path.cells, once.cells) << "seed " << seed;
  }
}

}  // namespace
}  // namespace gridsweep
