#include "tests/support/map_regions.hpp"

#include <algorithm>
#include <array>

namespace gridsweep::testing_support {

std::string numbered_robot_id(int number) {
  // Built with += rather than "r" + ...: GCC 12 raises a false -Wrestrict on
  // operator+(const char*, std::string&&) under optimisation.
  std::string id = "r";
  id += std::to_string(number);
  return id;
}

std::vector<int> free_region_walk(const Grid& grid, int from) {
  std::vector<bool> seen(static_cast<std::size_t>(grid.size()), false);
  std::vector<int> walk{from};
  seen[static_cast<std::size_t>(from)] = true;
  std::array<int, 4> next{};
  for (std::size_t head = 0; head < walk.size(); ++head) {
    const int count = grid.free_neighbours(walk[head], next);
    for (int k = 0; k < count; ++k) {
      const int cell = next[static_cast<std::size_t>(k)];
      if (seen[static_cast<std::size_t>(cell)]) continue;
      seen[static_cast<std::size_t>(cell)] = true;
      walk.push_back(cell);
    }
  }
  return walk;
}

std::vector<bool> reachable_from(const Grid& grid, int from) {
  std::vector<bool> reached(static_cast<std::size_t>(grid.size()), false);
  for (int cell : free_region_walk(grid, from)) reached[static_cast<std::size_t>(cell)] = true;
  return reached;
}

std::vector<int> largest_free_region(const Grid& grid) {
  std::vector<int> largest;
  std::vector<bool> claimed(static_cast<std::size_t>(grid.size()), false);
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (!grid.is_free(cell) || claimed[static_cast<std::size_t>(cell)]) continue;
    std::vector<int> region = free_region_walk(grid, cell);
    for (int member : region) claimed[static_cast<std::size_t>(member)] = true;
    if (region.size() > largest.size()) largest = std::move(region);
  }
  return largest;
}

Grid only_region(const Grid& grid, const std::vector<int>& region) {
  std::vector<bool> blocked(static_cast<std::size_t>(grid.size()), true);
  for (int cell : region) blocked[static_cast<std::size_t>(cell)] = false;
  return Grid(grid.rows(), grid.cols(), std::move(blocked));
}

Grid random_obstacle_grid(std::mt19937_64& rng, int rows, int cols, int blocked_percent) {
  std::vector<bool> obstacle(static_cast<std::size_t>(rows * cols));
  for (std::size_t i = 0; i < obstacle.size(); ++i)
    obstacle[i] = static_cast<int>(rng() % 100) < blocked_percent;
  return Grid(rows, cols, obstacle);
}

RandomArea random_area(std::uint64_t seed, int rows, int cols, int blocked_percent) {
  std::mt19937_64 rng(seed);
  RandomArea area{random_obstacle_grid(rng, rows, cols, blocked_percent), {}, 0};
  area.cells = largest_free_region(area.grid);
  std::sort(area.cells.begin(), area.cells.end());
  area.start = area.cells[static_cast<std::size_t>(rng() % area.cells.size())];
  return area;
}

}  // namespace gridsweep::testing_support
