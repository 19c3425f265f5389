#include "core/metrics.hpp"

#include <algorithm>

#include "core/breadth_first.hpp"

namespace gridsweep {

namespace {

Cell step_between(Cell from, Cell to) { return {to.row - from.row, to.col - from.col}; }

int turn_between(Cell a, Cell b) {
  if (a == b) return 0;
  if (a.row == -b.row && a.col == -b.col) return 2;
  return 1;
}

/// Largest BFS distance over free cells from any reachable cell to cover
/// to its nearest start; unreachable cells are not counted.
int farthest_from_starts(const Problem& problem) {
  BreadthFirst search(problem.grid());
  // Cells are reached in order of distance: the last to cover is a farthest one.
  const std::vector<int>& order = search.search(problem.start_indices());
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    if (problem.to_cover(*it)) return search.distance(*it);
  }
  return 0;
}

/// Cells to cover in each robot's sub-area.
std::vector<int> cover_sizes(const Problem& problem, const Partition& partition) {
  const int n = problem.robot_count();
  if (problem.covers_every_free_cell()) return partition.area_sizes(n);
  std::vector<int> sizes(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < problem.grid().size(); ++i) {
    const int owner = partition.owner_of(i);
    if (owner >= 0 && owner < n && problem.to_cover(i)) ++sizes[static_cast<std::size_t>(owner)];
  }
  return sizes;
}

}  // namespace

int count_turns(const CoveragePath& path) {
  int turns = 0;
  for (std::size_t i = 2; i < path.cells.size(); ++i) {
    turns += turn_between(step_between(path.cells[i - 2], path.cells[i - 1]),
                          step_between(path.cells[i - 1], path.cells[i]));
  }
  return turns;
}

int lower_bound(const Problem& problem) {
  const int reachable = problem.cover_count() - static_cast<int>(problem.unreachable_cells().size());
  const int n = problem.robot_count();
  const int share = (reachable + n - 1) / n;
  return std::max(share, 1 + farthest_from_starts(problem));
}

void compute_metrics(const Problem& problem, Plan& plan) {
  const int n = problem.robot_count();
  const std::vector<int> sizes = cover_sizes(problem, plan.partition);
  plan.robots.assign(static_cast<std::size_t>(n), {});
  Metrics& m = plan.metrics;
  m.robots = n;
  m.free_cells = 0;
  m.llp = 0;
  m.tpt = 0;
  m.total_length = 0;
  m.makespan_cost = 0.0;
  m.makespan_time = 0.0;
  for (int r = 0; r < n; ++r) {
    RobotFigures& f = plan.robots[static_cast<std::size_t>(r)];
    const CoveragePath& path = plan.paths[static_cast<std::size_t>(r)];
    f.area_cells = sizes[static_cast<std::size_t>(r)];
    f.length = static_cast<int>(path.cells.size());
    f.turns = count_turns(path);
    m.free_cells += f.area_cells;
    m.llp = std::max(m.llp, f.length);
    m.tpt += f.turns;
    m.total_length += f.length;
    m.makespan_cost = std::max(m.makespan_cost, f.length + plan.options.turn_cost * f.turns);
    m.makespan_time =
        std::max(m.makespan_time, f.length / problem.robots()[static_cast<std::size_t>(r)].speed);
  }
  m.lower_bound = lower_bound(problem);
  m.llp_ratio = m.lower_bound > 0 ? static_cast<double>(m.llp) / m.lower_bound : 0.0;
}

}  // namespace gridsweep
