// RPEP's three states and the redistribution, seen through the partitions
// they produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/partition/redistribute.hpp"
#include "core/partition/rpep.hpp"
#include "core/validate.hpp"
#include "tests/support/drawn_map.hpp"
#include "tests/support/generated_maps.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;

int owner_at(const Problem& problem, const Partition& p, int row, int col) {
  return p.owner_of(problem.grid().index({row, col}));
}

TEST(RpepFreeState, ASingleRobotClaimsEveryCell) {
  const Problem problem = drawn_problem(R"(
0....
.....
..#..
)");
  const Partition p = partition_rpep(problem, {}, {});
  for (int i = 0; i < problem.grid().size(); ++i) {
    EXPECT_EQ(p.owner_of(i), problem.grid().is_free(i) ? 0 : kNoOwner) << to_string(problem.grid().cell(i));
  }
}

TEST(RpepFreeState, RobotsInACorridorSplitItBetweenThem) {
  // Each robot can only grow along the corridor, one cell a round, so the
  // corridor is split where they meet.
  const Problem problem = drawn_problem("0........1\n");
  const Partition p = partition_rpep(problem, {}, {});
  EXPECT_EQ(p.area_sizes(2), (std::vector<int>{5, 5}));
}

TEST(RpepFreeState, DistanceRewardSendsRobotsApart) {
  // With k2 = 0 only RFD counts: robot 0's first step goes away from 1.
  const Problem problem = drawn_problem(R"(
.....
..0..
.....
.....
..1..
)");
  const Partition p = partition_rpep(problem, {1.0, 0.0}, {});
  EXPECT_EQ(owner_at(problem, p, 0, 2), 0);
  EXPECT_EQ(owner_at(problem, p, 4, 2), 1);
}

TEST(RpepFreeState, StraightnessRewardKeepsGoingStraight) {
  // With k1 = 0 only RFA counts: once moving right, robot 0 keeps going right
  // along the top row before it ever turns.
  const Problem problem = drawn_problem(R"(
0......
.......
)");
  const Partition p = partition_rpep(problem, {0.0, 1.0}, {});
  for (int c = 0; c < 7; ++c) EXPECT_EQ(owner_at(problem, p, 0, c), 0);
}

TEST(RpepPseudoBlockingState, AStuckRobotJumpsToItsFrontierAndGoesOn) {
  // Robot 0 walks into the dead end on the right first (straight ahead), then is
  // pseudo-blocked and resumes from a frontier cell of its sub-area: in the
  // end it claims every cell, since it is alone.
  const Problem problem = drawn_problem(R"(
0....#
.###..
......
)");
  const Partition p = partition_rpep(problem, {0.0, 1.0}, {});
  EXPECT_EQ(p.area_sizes(1), (std::vector<int>{problem.grid().free_count()}));
}

TEST(RpepBlockingState, AnEnclosedRobotStopsWhileOthersGoOn) {
  // Robot 1 is walled into a pocket of two cells; 0 gets all the rest.
  const Problem problem = drawn_problem(R"(
0.....
......
######
#1.###
)");
  const Partition p = partition_rpep(problem, {}, {});
  EXPECT_EQ(p.area_sizes(2), (std::vector<int>{12, 2}));
}

TEST(Redistribution, EvensOutAnUnbalancedPartition) {
  const Problem problem = drawn_problem(R"(
0.........
..........
..........
.........1
)");
  Partition p{std::vector<int>(40, 0)};
  p.owner[static_cast<std::size_t>(problem.start_index(1))] = 1;
  redistribute(problem, p, {});
  EXPECT_EQ(p.area_sizes(2), (std::vector<int>{20, 20}));
}

TEST(Redistribution, NeverTakesADonorsStartNorDisconnectsIt) {
  // Robot 1's only link to most of its cells is the corridor cell next to its
  // start; robot 0 may not cut it.
  const Problem problem = drawn_problem(R"(
0.#.....
..1.....
..#.....
)");
  Partition p = partition_rpep(problem, {}, {});
  redistribute(problem, p, {});
  Plan plan;
  plan.partition = p;
  for (const Violation& v : validate(problem, plan)) {
    EXPECT_NE(v.rule, "area-connected") << v.message;
    EXPECT_NE(v.rule, "start-in-area") << v.message;
  }
}

TEST(Redistribution, PaperAreaAMapsEndWithinTwoCells) {
  // shared/ sits beside a checkout, not inside the container image's build.
  if (!std::filesystem::exists(std::string(GRIDSWEEP_SHARED_DIR) + "/bench/maps/paper-a-1.json")) {
    GTEST_SKIP() << "no shared/bench beside the repository";
  }
  for (int k = 1; k <= 5; ++k) {
    const Problem problem = testing_support::bench_problem("maps/paper-a-" + std::to_string(k) + ".json");
    Partition p = partition_rpep(problem, {}, {});
    redistribute(problem, p, {});
    const std::vector<int> sizes = p.area_sizes(problem.robot_count());
    const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
    EXPECT_LE(*hi - *lo, 2) << "paper-a-" << k;
  }
}

}  // namespace
}  // namespace gridsweep
