// The weighted Voronoi split the refinement starts its compact search from.
#include "core/partition/balanced_voronoi.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/partition/voronoi.hpp"
#include "partition_checks.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::random_problem;
using testing_support::worst_share_deviation;

// The weights start at zero, the plain geodesic split, and the best split
// seen is kept, so the weighting can only help.
TEST(BalancedVoronoi, NeverMoreUnevenThanThePlainSplit) {
  int evener = 0;
  const int maps = testing_support::property_map_count(200);
  for (int seed = 1; seed <= maps; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const double plain = worst_share_deviation(problem, partition_voronoi(problem, {}));
    const double weighted = worst_share_deviation(problem, partition_balanced_voronoi(problem, {}));
    EXPECT_LE(weighted, std::max(plain, 1.0) + 1e-9) << "map seed " << seed;
    if (weighted + 2.0 < plain) ++evener;
  }
  // Most random maps with two or more robots start out uneven.
  EXPECT_GE(evener, maps / 3);
}

// On an open map the weights alone even the sizes out, to within a few
// diagonals of cells (a weight moves a boundary a diagonal at a time).
TEST(BalancedVoronoi, EvensOutAnOpenMap) {
  const Problem problem = testing_support::drawn_problem(R"(
0.........................1
...........................
...........................
...........................
...........................
...........................
...........................
..........2................
...........................
...........................
...........................
...........................
3..........................
)");
  const Partition partition = partition_balanced_voronoi(problem, {});
  ASSERT_TRUE(testing_support::is_valid_partition(problem, partition));
  const double fair = static_cast<double>(problem.grid().free_count()) / problem.robot_count();
  EXPECT_LE(worst_share_deviation(problem, partition), 0.15 * fair);
  EXPECT_GT(worst_share_deviation(problem, partition_voronoi(problem, {})), 0.2 * fair);
}

// Speeds set the shares: a robot twice as fast gets about twice the cells.
TEST(BalancedVoronoi, FasterRobotsGetMore) {
  const Grid grid(20, 20, std::vector<bool>(400, false));
  Problem problem(grid, {Robot{"r0", Cell{0, 0}, 2.0}, Robot{"r1", Cell{19, 19}, 1.0}});
  const std::vector<int> sizes = partition_balanced_voronoi(problem, {}).area_sizes(2);
  EXPECT_GT(sizes[0], sizes[1] * 3 / 2);
}

}  // namespace
}  // namespace gridsweep
