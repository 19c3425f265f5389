#include "core/partition/voronoi.hpp"

#include <vector>

#include "core/breadth_first.hpp"

namespace gridsweep {

namespace {

// The deadline is polled once per this many cells reached: a clock read per
// cell would cost more than the BFS step itself.
constexpr int kCellsPerDeadlineCheck = 4096;

}  // namespace

// A multi-source BFS whose queue is seeded with the starts in robot order
// settles every cell from the earliest-seeded nearest start, which is the
// lower robot index among equally near ones. Each cell joins the region of
// the neighbour it was reached from, so every region is a BFS tree rooted at
// its start and therefore connected.
Partition partition_voronoi(const Problem& problem, const Deadline& deadline) {
  const Grid& grid = problem.grid();
  Partition partition;
  partition.owner.assign(static_cast<std::size_t>(grid.size()), kNoOwner);
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    partition.owner[static_cast<std::size_t>(problem.start_index(robot))] = robot;
  }
  deadline.check();
  int reached = 0;
  BreadthFirst search(grid);
  search.search(problem.start_indices(), [&](int from, int to) {
    if (++reached % kCellsPerDeadlineCheck == 0) deadline.check();
    partition.owner[static_cast<std::size_t>(to)] = partition.owner[static_cast<std::size_t>(from)];
    return true;
  });
  return partition;
}

}  // namespace gridsweep
