// The partition contract, checked for each baseline partitioner on seeded
// generated maps and on hand-drawn edge cases.

#include <gtest/gtest.h>

#include "tests/property_count.hpp"

#include <functional>
#include <string>

#include "core/partition/balanced_voronoi.hpp"
#include "core/partition/darp.hpp"
#include "core/partition/voronoi.hpp"
#include "partition_checks.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::is_valid_partition;
using testing_support::random_problem;

constexpr int kGeneratedMaps = 240;

// Many generated maps admit no equal connected split, so DARP runs to
// max_iter on them; the contract must hold however long it runs, and a
// shorter run keeps the suite quick. DarpDefaults covers the published
// defaults on fewer maps.
DarpParams short_darp_run() {
  DarpParams params;
  params.max_iter = 300;
  return params;
}

struct Partitioner {
  std::string name;
  std::function<Partition(const Problem&)> run;
};

std::string partitioner_name(const ::testing::TestParamInfo<Partitioner>& info) { return info.param.name; }

class BaselineInvariants : public ::testing::TestWithParam<Partitioner> {};

TEST_P(BaselineInvariants, GeneratedMapsGetValidPartitions) {
  for (int seed = 1; seed <= testing_support::property_map_count(kGeneratedMaps); ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const Partition partition = GetParam().run(problem);
    ASSERT_TRUE(is_valid_partition(problem, partition))
        << "map seed " << seed << ": " << problem.grid().rows() << "x" << problem.grid().cols() << ", "
        << problem.robot_count() << " robots";
  }
}

TEST_P(BaselineInvariants, SameInputGivesSamePartition) {
  for (int seed = 1; seed <= testing_support::property_map_count(kGeneratedMaps); ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    ASSERT_EQ(GetParam().run(problem).owner, GetParam().run(problem).owner) << "map seed " << seed;
  }
}

TEST_P(BaselineInvariants, SingleCell) {
  const Problem problem = drawn_problem("0\n");
  const Partition partition = GetParam().run(problem);
  EXPECT_TRUE(is_valid_partition(problem, partition));
  EXPECT_EQ(partition.owner_of(0), 0);
}

TEST_P(BaselineInvariants, SingleRow) {
  const Problem problem = drawn_problem("0......1...#..2.\n");
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, SingleColumn) {
  const Problem problem = drawn_problem("0\n.\n.\n#\n.\n1\n");
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, AsManyRobotsAsCells) {
  const Problem problem = drawn_problem(R"(
012
3#4
567
)");
  const Partition partition = GetParam().run(problem);
  EXPECT_TRUE(is_valid_partition(problem, partition));
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    EXPECT_EQ(partition.area_sizes(problem.robot_count())[static_cast<std::size_t>(robot)], 1)
        << "robot " << robot;
  }
}

TEST_P(BaselineInvariants, RobotsSideBySide) {
  const Problem problem = drawn_problem(R"(
..........
..0123....
..........
..........
)");
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, OneWideCorridors) {
  const Problem problem = drawn_problem(R"(
0.........#.....
#########.#.###.
..........#...#.
.##########.#.#.
......1.....#..2
#############.##
3...............
)");
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, RobotsInSeparateComponents) {
  const Problem problem = drawn_problem(R"(
0....#..1.
.....#....
....2#....
)");
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, UnreachableCellsStayOwnerless) {
  const Problem problem = drawn_problem(R"(
0.....
####..
..#...
..#..1
)");
  ASSERT_EQ(problem.unreachable_cells().size(), 4U);
  EXPECT_TRUE(is_valid_partition(problem, GetParam().run(problem)));
}

TEST_P(BaselineInvariants, PassedDeadlineThrows) {
  const Problem problem = random_problem(7);
  const Deadline passed = Deadline::after(std::chrono::milliseconds(-1));
  const auto run = [&] {
    if (GetParam().name == "darp") return partition_darp(problem, DarpParams{}, 1, passed);
    if (GetParam().name == "balanced_voronoi") return partition_balanced_voronoi(problem, passed);
    return partition_voronoi(problem, passed);
  };
  EXPECT_THROW(run(), DeadlineExceeded);
}

TEST(DarpDefaults, GeneratedMapsGetValidPartitions) {
  for (int seed = 1; seed <= 12; ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const Partition partition = partition_darp(problem, DarpParams{}, 5, {});
    ASSERT_TRUE(is_valid_partition(problem, partition)) << "map seed " << seed;
    ASSERT_EQ(partition.owner, partition_darp(problem, DarpParams{}, 5, {}).owner) << "map seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Baselines, BaselineInvariants,
    ::testing::Values(
        Partitioner{"darp", [](const Problem& p) { return partition_darp(p, short_darp_run(), 1, {}); }},
        Partitioner{"voronoi", [](const Problem& p) { return partition_voronoi(p, {}); }},
        Partitioner{"balanced_voronoi", [](const Problem& p) { return partition_balanced_voronoi(p, {}); }}),
    partitioner_name);

}  // namespace
}  // namespace gridsweep
