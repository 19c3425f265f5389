// ISTC on single sub-areas: exact on whole mega-cells, complete elsewhere.
#include <gtest/gtest.h>

#include <set>

#include "core/coverage/istc.hpp"
#include "core/metrics.hpp"
#include "tests/support/drawn_map.hpp"
#include "tests/support/generated_maps.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;

CoveragePath cover(const Problem& problem) {
  SubArea area;
  for (int i = 0; i < problem.grid().size(); ++i) {
    if (problem.grid().is_free(i)) area.cells.push_back(i);
  }
  area.start = problem.start_index(0);
  return plan_istc(problem.grid(), area, {}, {});
}

::testing::AssertionResult covers_with_steps(const Problem& problem, const CoveragePath& path) {
  std::set<Cell> seen(path.cells.begin(), path.cells.end());
  for (std::size_t s = 1; s < path.cells.size(); ++s) {
    const Cell a = path.cells[s - 1];
    const Cell b = path.cells[s];
    if (std::abs(a.row - b.row) + std::abs(a.col - b.col) != 1) {
      return ::testing::AssertionFailure() << "jump from " << to_string(a) << " to " << to_string(b);
    }
  }
  for (int i = 0; i < problem.grid().size(); ++i) {
    if (problem.grid().is_free(i) && seen.count(problem.grid().cell(i)) == 0) {
      return ::testing::AssertionFailure() << "cell " << to_string(problem.grid().cell(i)) << " not covered";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Istc, WholeMegaCellsGiveAHamiltonianPath) {
  const Problem problem = drawn_problem(R"(
..##....
..##....
...0....
........
##..##..
##..##..
)");
  const CoveragePath path = cover(problem);
  EXPECT_TRUE(covers_with_steps(problem, path));
  EXPECT_EQ(path.cells.front(), (Cell{2, 3}));
  EXPECT_EQ(static_cast<int>(path.cells.size()), problem.grid().free_count());
}

TEST(Istc, StartOutsideTheMegaCellsWalksToThem) {
  const Problem problem = drawn_problem(R"(
0#....
.#....
......
)");
  const CoveragePath path = cover(problem);
  EXPECT_TRUE(covers_with_steps(problem, path));
  EXPECT_EQ(path.cells.front(), (Cell{0, 0}));
}

TEST(Istc, AStripBesideTheTreeCostsOneStepACell) {
  // The bottom row lies outside every mega-cell; the detour along it
  // rejoins the cycle, so no cell is visited twice.
  const Problem problem = drawn_problem(R"(
0...
....
....
)");
  const CoveragePath path = cover(problem);
  EXPECT_TRUE(covers_with_steps(problem, path));
  EXPECT_EQ(path.cells.size(), 12U);
}

TEST(Istc, NoMegaCellsAtAll) {
  const Problem problem = drawn_problem(R"(
0.#.#
#...#
..#..
)");
  const CoveragePath path = cover(problem);
  EXPECT_TRUE(covers_with_steps(problem, path));
}

TEST(Istc, PartialMegaCellsOnGeneratedMaps) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Problem problem = testing_support::generated_problem({15, 19, 0.25, 1, seed});
    const CoveragePath path = cover(problem);
    ASSERT_TRUE(covers_with_steps(problem, path)) << "seed " << seed;
    ASSERT_EQ(path.cells.front(), problem.robots()[0].start) << "seed " << seed;
    EXPECT_LE(static_cast<int>(path.cells.size()), 2 * problem.grid().free_count()) << "seed " << seed;
  }
}

/// A generated map's free cells placed into a larger map at an offset,
/// with other free cells all around that are not part of the sub-area.
struct Placed {
  Grid grid;
  SubArea area;
};

Placed placed_at(const Problem& problem, Cell offset) {
  const Grid& small = problem.grid();
  const int rows = small.rows() + offset.row + 3;
  const int cols = small.cols() + offset.col + 5;
  std::vector<bool> blocked(static_cast<std::size_t>(rows * cols), false);
  SubArea area;
  for (int i = 0; i < small.size(); ++i) {
    const Cell c = small.cell(i);
    const int j = (c.row + offset.row) * cols + c.col + offset.col;
    if (small.is_free(i)) {
      area.cells.push_back(j);
    } else {
      blocked[static_cast<std::size_t>(j)] = true;
    }
  }
  const Cell s = problem.robots()[0].start;
  area.start = (s.row + offset.row) * cols + s.col + offset.col;
  return {Grid(rows, cols, std::move(blocked)), std::move(area)};
}

// ISTC plans each sub-area in a cut-out of the map: the path must be the
// one it plans on the whole map, wherever on it the area lies, as long as
// the area keeps its place among the 2x2 mega-cells (even offsets).
TEST(Istc, ThePathDependsOnTheAreaAloneNotOnTheMapAroundIt) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Problem problem = testing_support::generated_problem({15, 19, 0.25, 1, seed});
    const CoveragePath alone = cover(problem);
    for (const Cell offset : {Cell{2, 0}, Cell{0, 4}, Cell{6, 8}}) {
      const Placed big = placed_at(problem, offset);
      const CoveragePath there = plan_istc(big.grid, big.area, {}, {});
      ASSERT_EQ(there.cells.size(), alone.cells.size()) << "seed " << seed;
      for (std::size_t k = 0; k < alone.cells.size(); ++k) {
        const Cell expected{alone.cells[k].row + offset.row, alone.cells[k].col + offset.col};
        ASSERT_EQ(there.cells[k], expected) << "seed " << seed << " step " << k;
      }
    }
  }
}

}  // namespace
}  // namespace gridsweep
