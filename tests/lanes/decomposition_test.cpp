// The boustrophedon decomposition on drawn maps: where regions begin and
// end, and which way each is swept.
#include <gtest/gtest.h>

#include <set>

#include "core/lanes/decomposition.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep::lanes {
namespace {

using testing_support::drawn_problem;

std::vector<bool> free_cells(const Grid& grid) {
  std::vector<bool> out(static_cast<std::size_t>(grid.size()));
  for (int i = 0; i < grid.size(); ++i) out[static_cast<std::size_t>(i)] = grid.is_free(i);
  return out;
}

TEST(Decomposition, EmptyRectangleIsOneRegionSweptAlongItsLongSide) {
  const Problem problem = drawn_problem(R"(
0.........
..........
..........
)");
  const Grid& grid = problem.grid();
  for (const Axis runs : {Axis::kRows, Axis::kColumns}) {
    const Decomposition d = decompose(grid, free_cells(grid), runs);
    ASSERT_EQ(d.regions.size(), 1U);
    EXPECT_EQ(d.regions[0].axis, Axis::kRows);
    EXPECT_EQ(d.regions[0].cells.size(), 30U);
  }
}

TEST(Decomposition, AnObstacleInTheMiddleSplitsTheRunsIntoFourRegions) {
  // Row runs: one above, two beside the block, one below.
  const Problem problem = drawn_problem(R"(
0......
.......
..###..
..###..
.......
)");
  const Grid& grid = problem.grid();
  const Decomposition d = decompose(grid, free_cells(grid), Axis::kRows);
  ASSERT_EQ(d.regions.size(), 4U);
  std::set<int> regions;
  for (int i = 0; i < grid.size(); ++i) {
    if (grid.is_free(i)) {
      ASSERT_GE(d.region_of[static_cast<std::size_t>(i)], 0);
      regions.insert(d.region_of[static_cast<std::size_t>(i)]);
    } else {
      EXPECT_EQ(d.region_of[static_cast<std::size_t>(i)], -1);
    }
  }
  EXPECT_EQ(regions.size(), 4U);
  // The regions beside the block are 2 wide and 2 tall: swept either way,
  // rows on the tie; the one above is 2 rows of 7.
  EXPECT_EQ(d.regions[static_cast<std::size_t>(d.region_of[0])].axis, Axis::kRows);
}

TEST(Decomposition, ATallNarrowRegionIsSweptAlongColumns) {
  const Problem problem = drawn_problem(R"(
0.#
..#
..#
..#
..#
)");
  const Grid& grid = problem.grid();
  const Decomposition d = decompose(grid, free_cells(grid), Axis::kRows);
  ASSERT_EQ(d.regions.size(), 1U);
  EXPECT_EQ(d.regions[0].axis, Axis::kColumns);
}

TEST(Decomposition, RunsOfCellsAreSortedAndMaximal) {
  const Problem problem = drawn_problem(R"(
0.#..
.....
)");
  const Grid& grid = problem.grid();
  std::vector<int> cells;
  for (int i = 0; i < grid.size(); ++i) {
    if (grid.is_free(i)) cells.push_back(i);
  }
  const std::vector<Lane> rows = runs_of(grid, cells, Axis::kRows);
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(rows[0].first, (Cell{0, 0}));
  EXPECT_EQ(rows[0].length, 2);
  EXPECT_EQ(rows[1].first, (Cell{0, 3}));
  EXPECT_EQ(rows[2].length, 5);
  EXPECT_EQ(rows[2].last(), (Cell{1, 4}));
  const std::vector<Lane> columns = runs_of(grid, cells, Axis::kColumns);
  ASSERT_EQ(columns.size(), 5U);
  EXPECT_EQ(columns[2].first, (Cell{1, 2}));
  EXPECT_EQ(columns[2].length, 1);
}

}  // namespace
}  // namespace gridsweep::lanes
