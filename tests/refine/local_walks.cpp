// Local areas and walks the polish and distance-table tests start from.
#include "tests/refine/local_walks.hpp"

#include <algorithm>
#include <array>
#include <random>

#include "tests/support/map_regions.hpp"

namespace gridsweep::testing_support {

using refine_detail::crop;
using refine_detail::LocalArea;

LocalArea random_local_area(std::uint64_t seed, int rows, int cols, int blocked) {
  std::mt19937_64 rng(seed);
  const Grid grid = testing_support::random_obstacle_grid(rng, rows, cols, blocked);
  const std::vector<int> region = testing_support::largest_free_region(grid);
  std::vector<int> cells = region;
  std::sort(cells.begin(), cells.end());
  return crop(grid, cells, region.front(), 0, 0);
}

std::vector<int> breadth_first_walk(const LocalArea& area) {
  const std::vector<int> order = free_region_walk(area.grid, area.start);
  std::vector<int> walk{order.front()};
  for (std::size_t k = 1; k < order.size(); ++k) {
    // The shortest path from the walk's end to the next cell: a BFS back
    // from that cell.
    std::vector<int> parent(static_cast<std::size_t>(area.grid.size()), -1);
    std::vector<int> queue{order[k]};
    parent[static_cast<std::size_t>(order[k])] = order[k];
    std::array<int, 4> next{};
    for (std::size_t h = 0; h < queue.size() && parent[static_cast<std::size_t>(walk.back())] < 0; ++h) {
      const int n = area.grid.free_neighbours(queue[h], next);
      for (int m = 0; m < n; ++m) {
        const int j = next[static_cast<std::size_t>(m)];
        if (parent[static_cast<std::size_t>(j)] < 0) {
          parent[static_cast<std::size_t>(j)] = queue[h];
          queue.push_back(j);
        }
      }
    }
    for (int c = walk.back(); c != order[k];) {
      c = parent[static_cast<std::size_t>(c)];
      walk.push_back(c);
    }
  }
  return walk;
}

}  // namespace gridsweep::testing_support
