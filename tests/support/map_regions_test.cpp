// The region walks the generated maps are cut down with.
#include "tests/support/map_regions.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/drawn_map.hpp"

namespace gridsweep::testing_support {
namespace {

TEST(MapRegions, WalkMeetsCellsBreadthFirstInNeighbourOrder) {
  const Problem ring = drawn_problem(R"(
0..
.#.
...
)");
  const Grid& grid = ring.grid();
  // From [1, 0]: up, right (blocked), down, left (outside) first.
  EXPECT_EQ(free_region_walk(grid, 3), (std::vector<int>{3, 0, 6, 1, 7, 2, 8, 5}));
}

TEST(MapRegions, LargestRegionIsTheFirstOnATie) {
  const Problem pockets = drawn_problem(R"(
0.#..
###..
..#..
)");
  const Grid& grid = pockets.grid();
  // [0, 0]-[0, 1] and [2, 0]-[2, 1] hold two cells; the right block six.
  EXPECT_EQ(largest_free_region(grid), (std::vector<int>{3, 4, 8, 9, 13, 14}));
  const Problem tie = drawn_problem("0.#..\n");
  EXPECT_EQ(largest_free_region(tie.grid()), (std::vector<int>{0, 1}));
}

TEST(MapRegions, OnlyRegionBlocksTheRest) {
  const Problem pair = drawn_problem("0.#..\n");
  const Grid& grid = pair.grid();
  const Grid kept = only_region(grid, largest_free_region(grid));
  EXPECT_EQ(kept.free_count(), 2);
  EXPECT_TRUE(kept.is_free(0));
  EXPECT_FALSE(kept.is_free(3));
  EXPECT_EQ(reachable_from(grid, 3), (std::vector<bool>{false, false, false, true, true}));
}

}  // namespace
}  // namespace gridsweep::testing_support
