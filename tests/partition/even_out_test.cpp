// Evening sub-area sizes out along chains of neighbouring sub-areas.
#include "core/partition/even_out.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/partition/voronoi.hpp"
#include "partition_checks.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::is_valid_partition;
using testing_support::random_problem;

/// The largest amount a sub-area holds over its share.
double worst_excess(const Problem& problem, const Partition& partition) {
  const std::vector<double> shares = fair_shares(problem, partition);
  const std::vector<int> sizes = partition.area_sizes(problem.robot_count());
  double worst = 0.0;
  for (std::size_t r = 0; r < sizes.size(); ++r) worst = std::max(worst, sizes[r] - shares[r]);
  return worst;
}

Partition evened(const Problem& problem, Partition partition) {
  even_out(problem, partition, fair_shares(problem, partition), {});
  return partition;
}

// Every sub-area stays connected and keeps its start, on many maps, and no
// sub-area ends further over its share than the largest was before.
TEST(EvenOut, KeepsThePartitionValidAndNeverWorsens) {
  int evener = 0;
  const int maps = testing_support::property_map_count(200);
  for (int seed = 1; seed <= maps; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const Partition plain = partition_voronoi(problem, {});
    const Partition even = evened(problem, plain);
    ASSERT_TRUE(is_valid_partition(problem, even)) << "map seed " << seed;
    EXPECT_LE(worst_excess(problem, even), std::max(worst_excess(problem, plain), 1.0) + 1e-9)
        << "map seed " << seed;
    if (worst_excess(problem, even) + 2.0 < worst_excess(problem, plain)) ++evener;
  }
  EXPECT_GE(evener, maps / 3);
}

TEST(EvenOut, SameInputSameOutput) {
  for (int seed = 1; seed <= 20; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const Partition plain = partition_voronoi(problem, {});
    EXPECT_EQ(evened(problem, plain).owner, evened(problem, plain).owner) << "map seed " << seed;
  }
}

// Robot 0's plain share is the left column only; robot 2 sits far right.
// The cells reach robot 0 through robot 1's sub-area: a chain of two hops.
TEST(EvenOut, PassesCellsThroughAMiddleSubArea) {
  const Problem problem = drawn_problem(R"(
0..............
...............
1..............
...............
..............2
)");
  const Partition even = evened(problem, partition_voronoi(problem, {}));
  ASSERT_TRUE(is_valid_partition(problem, even));
  EXPECT_LE(worst_excess(problem, even), 1.0);
}

// A robot walled into a dead end behind another robot's start can hold no
// more than the dead end: evening out leaves that as it is and stays valid.
TEST(EvenOut, LeavesARobotBehindAnotherStartAlone) {
  const Problem problem = drawn_problem(R"(
#########
01.......
#########
)");
  const Partition even = evened(problem, partition_voronoi(problem, {}));
  ASSERT_TRUE(is_valid_partition(problem, even));
  EXPECT_EQ(even.area_sizes(2)[0], 1);
}

// A 1-wide corridor: cells move only from a sub-area's far end, and the
// sizes end within a cell of the shares.
TEST(EvenOut, EvensACorridor) {
  const Problem problem = drawn_problem(R"(
0.......1........2
)");
  const Partition even = evened(problem, partition_voronoi(problem, {}));
  ASSERT_TRUE(is_valid_partition(problem, even));
  EXPECT_LE(worst_excess(problem, even), 1.0);
}

// Shares are per connected part of the map: two robots in a small room and
// one in a large room each get their own room's cells.
TEST(EvenOut, SharesFollowTheMapsConnectedParts) {
  const Problem problem = drawn_problem(R"(
0.#2.......
..#........
1.#........
)");
  const Partition plain = partition_voronoi(problem, {});
  const std::vector<double> shares = fair_shares(problem, plain);
  EXPECT_DOUBLE_EQ(shares[0], 3.0);
  EXPECT_DOUBLE_EQ(shares[1], 3.0);
  EXPECT_DOUBLE_EQ(shares[2], 24.0);
}

// Every chain leaves a valid partition, so a passed deadline stops it with
// the partition as it stands instead of throwing.
TEST(EvenOut, APassedDeadlineLeavesThePartitionAsItIs) {
  const Problem problem = drawn_problem(R"(
0..............
...............
1..............
...............
..............2
)");
  Partition partition = partition_voronoi(problem, {});
  const Partition before = partition;
  const Deadline passed(Deadline::Clock::now() - std::chrono::seconds(1));
  even_out(problem, partition, fair_shares(problem, partition), passed);
  EXPECT_EQ(partition.owner, before.owner);
}

TEST(EvenOut, OneRobotIsLeftAlone) {
  const Problem problem = drawn_problem(R"(
0..
...
)");
  const Partition plain = partition_voronoi(problem, {});
  EXPECT_EQ(evened(problem, plain).owner, plain.owner);
}

}  // namespace
}  // namespace gridsweep
