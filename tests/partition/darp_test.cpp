#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/partition/darp.hpp"
#include "core/partition/voronoi.hpp"
#include "partition_checks.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::is_valid_partition;
using testing_support::random_problem;
using testing_support::worst_share_deviation;

// DARP's stopping rule: every share within max(1, cc_variation * f) of f.
::testing::AssertionResult shares_within_tolerance(const Problem& problem, const Partition& partition,
                                                   const DarpParams& params) {
  const double fair = static_cast<double>(problem.grid().free_count()) / problem.robot_count();
  const double tolerance = std::max(1.0, params.cc_variation * fair);
  const std::vector<int> sizes = partition.area_sizes(problem.robot_count());
  for (std::size_t robot = 0; robot < sizes.size(); ++robot) {
    if (std::abs(sizes[robot] - fair) > tolerance) {
      return ::testing::AssertionFailure() << "robot " << robot << " holds " << sizes[robot]
                                           << " cells, fair share " << fair << ", tolerance " << tolerance;
    }
  }
  return ::testing::AssertionSuccess();
}

// Many generated maps admit no equal connected split, so DARP runs to
// max_iter on them; a shorter run keeps the suite quick and the properties
// checked here do not depend on the iteration count.
DarpParams short_run() {
  DarpParams params;
  params.max_iter = 300;
  return params;
}

TEST(Darp, NeverLessBalancedThanVoronoi) {
  // Iteration 0 of DARP is the Voronoi split, and DARP keeps the most
  // balanced connected assignment it meets.
  for (int seed = 1; seed <= testing_support::property_map_count(200); ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const double darp = worst_share_deviation(problem, partition_darp(problem, short_run(), 1, {}));
    const double voronoi = worst_share_deviation(problem, partition_voronoi(problem, {}));
    ASSERT_LE(darp, voronoi) << "map seed " << seed;
  }
}

TEST(Darp, BalancesRobotsStartingInOneCorner) {
  const Problem problem = drawn_problem(R"(
0.1.................
....................
2.3.................
....................
....................
....................
....................
....................
....................
....................
....................
....................
....................
....................
....................
....................
)");
  const Partition partition = partition_darp(problem, DarpParams{}, 1, {});
  EXPECT_TRUE(is_valid_partition(problem, partition));
  EXPECT_TRUE(shares_within_tolerance(problem, partition, DarpParams{}));
}

TEST(Darp, BalancesAroundObstacles) {
  const Problem problem = drawn_problem(R"(
0.........#.........
..........#.........
...####...#...####..
...####.......####..
..........1.........
....................
######..######..####
....................
.....2..............
.........#########..
.........#.......3..
....................
)");
  const Partition partition = partition_darp(problem, DarpParams{}, 1, {});
  EXPECT_TRUE(is_valid_partition(problem, partition));
  EXPECT_TRUE(shares_within_tolerance(problem, partition, DarpParams{}));
}

TEST(Darp, SeedActsOnlyThroughTheRandomPerturbation) {
  DarpParams no_noise = short_run();
  no_noise.random_level = 0.0;
  for (int seed = 1; seed <= 20; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    ASSERT_EQ(partition_darp(problem, no_noise, 1, {}).owner, partition_darp(problem, no_noise, 99, {}).owner)
        << "map seed " << seed;
  }
}

TEST(Darp, ZeroIterationsGiveTheVoronoiSplit) {
  DarpParams no_iterations;
  no_iterations.max_iter = 0;
  for (int seed = 1; seed <= 50; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    ASSERT_EQ(partition_darp(problem, no_iterations, 1, {}).owner, partition_voronoi(problem, {}).owner)
        << "map seed " << seed;
  }
}

}  // namespace
}  // namespace gridsweep
