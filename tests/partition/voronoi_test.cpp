#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "core/partition/voronoi.hpp"
#include "partition_checks.hpp"
#include "tests/property_count.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::random_problem;

constexpr int kUnreached = std::numeric_limits<int>::max();

std::vector<int> bfs_from(const Grid& grid, int start) {
  std::vector<int> distance(static_cast<std::size_t>(grid.size()), kUnreached);
  std::vector<int> queue{start};
  distance[static_cast<std::size_t>(start)] = 0;
  std::array<int, 4> next{};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int count = grid.free_neighbours(queue[head], next);
    for (int k = 0; k < count; ++k) {
      const auto cell = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
      if (distance[cell] != kUnreached) continue;
      distance[cell] = distance[static_cast<std::size_t>(queue[head])] + 1;
      queue.push_back(static_cast<int>(cell));
    }
  }
  return distance;
}

TEST(Voronoi, TiesGoToTheLowerRobotIndex) {
  const Problem problem = drawn_problem(R"(
0....
.....
....1
)");
  // Cells with r + c == 3 are equally far from both starts.
  // clang-format off
  const std::vector<int> expected{0, 0, 0, 0, 1,
                                  0, 0, 0, 1, 1,
                                  0, 0, 1, 1, 1};
  // clang-format on
  EXPECT_EQ(partition_voronoi(problem, {}).owner, expected);
}

TEST(Voronoi, EveryCellGoesToTheLowestIndexedNearestStart) {
  for (int seed = 1; seed <= testing_support::property_map_count(200); ++seed) {
    const Problem problem = random_problem(static_cast<std::uint64_t>(seed));
    const Grid& grid = problem.grid();
    std::vector<std::vector<int>> distance;
    distance.reserve(problem.robots().size());
    for (int robot = 0; robot < problem.robot_count(); ++robot) {
      distance.push_back(bfs_from(grid, problem.start_index(robot)));
    }
    const Partition partition = partition_voronoi(problem, {});
    for (int cell = 0; cell < grid.size(); ++cell) {
      if (!grid.is_free(cell)) continue;
      int nearest = 0;
      for (int robot = 1; robot < problem.robot_count(); ++robot) {
        if (distance[static_cast<std::size_t>(robot)][static_cast<std::size_t>(cell)] <
            distance[static_cast<std::size_t>(nearest)][static_cast<std::size_t>(cell)]) {
          nearest = robot;
        }
      }
      ASSERT_EQ(partition.owner_of(cell), nearest)
          << "map seed " << seed << ", cell " << to_string(grid.cell(cell));
    }
  }
}

}  // namespace
}  // namespace gridsweep
