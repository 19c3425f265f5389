#include "core/coverage/cover_only.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <deque>

namespace gridsweep {

namespace {

/// Shortest ways between two cells of one sub-area, searched no deeper than
/// a bound so that a way the path already takes costs little to confirm.
/// Its marks are stamped per search, so one object serves a whole path
/// without clearing a grid-sized array each time.
class AreaWays {
 public:
  AreaWays(const Grid& grid, const Partition& partition, int robot)
      : grid_(grid),
        partition_(partition),
        robot_(robot),
        stamp_(static_cast<std::size_t>(grid.size()), 0),
        parent_(static_cast<std::size_t>(grid.size()), -1) {}

  /// The cells after `from` up to and including `to` of a shortest way
  /// with fewer than `steps` steps, or empty when there is none.
  std::vector<int> shorter_than(int from, int to, int steps) {
    ++search_;
    queue_.clear();
    queue_.push_back(from);
    mark(from, -1);
    std::array<int, 4> next{};
    std::size_t level_end = queue_.size();
    int depth = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      if (head == level_end) {
        ++depth;
        level_end = queue_.size();
      }
      if (depth + 1 >= steps) break;
      const int cell = queue_[head];
      const int count = grid_.free_neighbours(cell, next);
      for (int k = 0; k < count; ++k) {
        const int n = next[static_cast<std::size_t>(k)];
        if (marked(n) || partition_.owner_of(n) != robot_) continue;
        mark(n, cell);
        if (n == to) return way_to(to, from);
        queue_.push_back(n);
      }
    }
    return {};
  }

 private:
  bool marked(int cell) const { return stamp_[static_cast<std::size_t>(cell)] == search_; }
  void mark(int cell, int parent) {
    stamp_[static_cast<std::size_t>(cell)] = search_;
    parent_[static_cast<std::size_t>(cell)] = parent;
  }
  std::vector<int> way_to(int to, int from) const {
    std::vector<int> way;
    for (int cell = to; cell != from; cell = parent_[static_cast<std::size_t>(cell)]) way.push_back(cell);
    std::reverse(way.begin(), way.end());
    return way;
  }

  const Grid& grid_;
  const Partition& partition_;
  int robot_;
  std::vector<int> stamp_;
  std::vector<int> parent_;
  std::vector<int> queue_;
  int search_ = 0;
};

CoveragePath trimmed_path(const Problem& problem, const Partition& partition, int robot,
                          const CoveragePath& path) {
  const Grid& grid = problem.grid();
  CoveragePath out;
  if (path.cells.empty()) return out;
  out.cells.push_back(path.cells.front());
  std::vector<bool> visited(static_cast<std::size_t>(grid.size()), false);
  AreaWays ways(grid, partition, robot);
  std::size_t last_target = 0;  // step of the path where `out` ends
  const int start = grid.index(path.cells.front());
  visited[static_cast<std::size_t>(start)] = true;
  for (std::size_t s = 1; s < path.cells.size(); ++s) {
    const int cell = grid.index(path.cells[s]);
    if (!problem.to_cover(cell) || visited[static_cast<std::size_t>(cell)]) continue;
    visited[static_cast<std::size_t>(cell)] = true;
    const int steps = static_cast<int>(s - last_target);
    const std::vector<int> shorter =
        steps > 1 ? ways.shorter_than(grid.index(path.cells[last_target]), cell, steps) : std::vector<int>{};
    if (shorter.empty()) {
      out.cells.insert(out.cells.end(), path.cells.begin() + static_cast<std::ptrdiff_t>(last_target + 1),
                       path.cells.begin() + static_cast<std::ptrdiff_t>(s + 1));
    } else {
      for (const int step : shorter) out.cells.push_back(grid.cell(step));
    }
    last_target = s;
  }
  return out;
}

}  // namespace

void fit_to_cover(const Problem& problem, Partition& partition, std::vector<CoveragePath>& paths) {
  const Grid& grid = problem.grid();
  for (std::size_t r = 0; r < paths.size(); ++r) {
    paths[r] = trimmed_path(problem, partition, static_cast<int>(r), paths[r]);
  }
  std::fill(partition.owner.begin(), partition.owner.end(), kNoOwner);
  for (std::size_t r = 0; r < paths.size(); ++r) {
    for (const Cell cell : paths[r].cells)
      partition.owner[static_cast<std::size_t>(grid.index(cell))] = static_cast<int>(r);
  }
}

namespace {

/// Marks every cell to cover and start in the 4-connected part of `seed`
/// through cells to cover and starts as joined, queueing each at the front.
void join_part(const Problem& problem, int seed, std::vector<bool>& joined, std::vector<bool>& seen,
               std::vector<int>& parent, std::deque<int>& queue) {
  const Grid& grid = problem.grid();
  std::vector<int> stack{seed};
  joined[static_cast<std::size_t>(seed)] = true;
  std::array<int, 4> next{};
  while (!stack.empty()) {
    const int cell = stack.back();
    stack.pop_back();
    parent[static_cast<std::size_t>(cell)] = -1;
    seen[static_cast<std::size_t>(cell)] = true;
    queue.push_front(cell);
    const int count = grid.free_neighbours(cell, next);
    for (int k = 0; k < count; ++k) {
      const int n = next[static_cast<std::size_t>(k)];
      if (joined[static_cast<std::size_t>(n)] || !problem.to_cover(n)) continue;
      joined[static_cast<std::size_t>(n)] = true;
      stack.push_back(n);
    }
  }
}

}  // namespace

std::vector<int> cells_not_needed(const Problem& problem) {
  const Grid& grid = problem.grid();
  const auto size = static_cast<std::size_t>(grid.size());
  std::vector<bool> joined(size, false);
  std::vector<bool> seen(size, false);
  std::vector<int> parent(size, -1);
  // A breadth-first search from every joined cell at once: joined cells are
  // at distance 0 (the front of the queue), so a part it reaches is joined
  // by a shortest way from all that is joined so far, and the search goes on
  // from the new cells without starting again.
  std::deque<int> queue;
  for (const int start : problem.start_indices()) {
    if (!joined[static_cast<std::size_t>(start)]) {
      joined[static_cast<std::size_t>(start)] = true;
      parent[static_cast<std::size_t>(start)] = -1;
      seen[static_cast<std::size_t>(start)] = true;
      queue.push_front(start);
      if (problem.to_cover(start)) {
        joined[static_cast<std::size_t>(start)] = false;
        join_part(problem, start, joined, seen, parent, queue);
      }
    }
  }
  std::array<int, 4> next{};
  while (!queue.empty()) {
    const int cell = queue.front();
    queue.pop_front();
    const int count = grid.free_neighbours(cell, next);
    for (int k = 0; k < count; ++k) {
      const int n = next[static_cast<std::size_t>(k)];
      if (joined[static_cast<std::size_t>(n)]) continue;
      if (problem.to_cover(n)) {
        // A part not joined yet: join the way here, then the part.
        for (int way = cell; way != -1 && !joined[static_cast<std::size_t>(way)];
             way = parent[static_cast<std::size_t>(way)]) {
          joined[static_cast<std::size_t>(way)] = true;
          queue.push_front(way);
        }
        join_part(problem, n, joined, seen, parent, queue);
        continue;
      }
      if (seen[static_cast<std::size_t>(n)]) continue;
      seen[static_cast<std::size_t>(n)] = true;
      parent[static_cast<std::size_t>(n)] = cell;
      queue.push_back(n);
    }
  }
  std::vector<int> out;
  for (int i = 0; i < grid.size(); ++i) {
    if (grid.is_free(i) && !joined[static_cast<std::size_t>(i)]) out.push_back(i);
  }
  return out;
}

}  // namespace gridsweep
