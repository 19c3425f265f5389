// crop: a sub-area copied into its own small grid.
#include "core/refine/local_area.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::crop;
using refine_detail::LocalArea;

// Crop keeps the area as the local grid's free cells, listed ascending and
// with the start in place, whatever the padding and the order the cells
// come in (it sorts only when they are not ascending already).
TEST(Crop, KeepsTheAreaAsTheLocalGridsFreeCellsAscending) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    const int rows = 5 + static_cast<int>(seed % 9);
    const int cols = 4 + static_cast<int>(seed % 7);
    const Grid grid = testing_support::random_obstacle_grid(rng, rows, cols, 30);
    std::vector<int> cells = testing_support::largest_free_region(grid);
    const int start = cells.front();
    std::shuffle(cells.begin(), cells.end(), rng);
    const LocalArea area =
        crop(grid, cells, start, static_cast<int>(seed % 2), static_cast<int>(seed / 2 % 2));
    EXPECT_TRUE(std::is_sorted(area.cells.begin(), area.cells.end())) << "seed " << seed;
    EXPECT_EQ(static_cast<int>(area.cells.size()), area.grid.free_count()) << "seed " << seed;
    for (int c : area.cells) EXPECT_TRUE(area.grid.is_free(c)) << "seed " << seed << ", cell " << c;
    EXPECT_EQ(area.to_global(area.grid.cell(area.start)), grid.cell(start)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace gridsweep
