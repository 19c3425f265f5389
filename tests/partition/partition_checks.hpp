#pragma once

// Invariant checkers and map makers shared by the baseline partitioner tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/partition/partition.hpp"
#include "core/problem.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep::testing_support {

/// A random map of random rectangles (up to 45 % obstacles) with 1 to 12
/// robots. Free cells outside the largest free component are blocked, so
/// every free cell is reachable from every start.
inline Problem random_problem(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng); };
  const int rows = uniform(1, 36);
  const int cols = uniform(1, 36);
  std::vector<bool> blocked(static_cast<std::size_t>(rows * cols), false);
  const int rectangles = uniform(0, rows * cols / 40 + 1);
  for (int k = 0; k < rectangles; ++k) {
    const int top = uniform(0, rows - 1);
    const int left = uniform(0, cols - 1);
    const int bottom = std::min(rows - 1, top + uniform(0, 6));
    const int right = std::min(cols - 1, left + uniform(0, 6));
    for (int r = top; r <= bottom; ++r) {
      for (int c = left; c <= right; ++c)
        blocked[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] =
            true;
    }
    if (std::count(blocked.begin(), blocked.end(), true) * 100 > 45LL * rows * cols) break;
  }
  blocked[static_cast<std::size_t>(uniform(0, rows * cols - 1))] = false;  // at least one free cell
  const Grid rough(rows, cols, std::move(blocked));
  Grid grid = only_region(rough, largest_free_region(rough));
  std::vector<int> free_cells;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (grid.is_free(cell)) free_cells.push_back(cell);
  }
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  const int robot_count = uniform(1, std::min(12, static_cast<int>(free_cells.size())));
  std::vector<Robot> robots;
  robots.reserve(static_cast<std::size_t>(robot_count));
  for (int robot = 0; robot < robot_count; ++robot) {
    robots.push_back(Robot{numbered_robot_id(robot), grid.cell(free_cells[static_cast<std::size_t>(robot)])});
  }
  return Problem(std::move(grid), std::move(robots));
}

/// The partition contract: obstacles and unreachable free cells have no
/// owner, every reachable free cell has one valid owner, and each region is
/// 4-connected and holds its robot's start. A failure names the cell and the
/// rule it breaks.
inline ::testing::AssertionResult is_valid_partition(const Problem& problem, const Partition& partition) {
  const Grid& grid = problem.grid();
  if (partition.owner.size() != static_cast<std::size_t>(grid.size())) {
    return ::testing::AssertionFailure()
           << "owner has " << partition.owner.size() << " entries for " << grid.size() << " cells";
  }
  std::vector<bool> unreachable(static_cast<std::size_t>(grid.size()), false);
  for (int cell : problem.unreachable_cells()) unreachable[static_cast<std::size_t>(cell)] = true;
  for (int cell = 0; cell < grid.size(); ++cell) {
    const int owner = partition.owner_of(cell);
    const bool ownerless = !grid.is_free(cell) || unreachable[static_cast<std::size_t>(cell)];
    if (ownerless && owner != kNoOwner) {
      return ::testing::AssertionFailure() << "cell " << to_string(grid.cell(cell))
                                           << (grid.is_free(cell) ? " is unreachable" : " is an obstacle")
                                           << " but robot " << owner << " owns it";
    }
    if (!ownerless && (owner < 0 || owner >= problem.robot_count())) {
      return ::testing::AssertionFailure()
             << "free cell " << to_string(grid.cell(cell)) << " has owner " << owner << ", not a robot index";
    }
  }
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    const int start = problem.start_index(robot);
    if (partition.owner_of(start) != robot) {
      return ::testing::AssertionFailure() << "start " << to_string(grid.cell(start)) << " of robot " << robot
                                           << " is owned by " << partition.owner_of(start);
    }
    std::vector<int> region_cells;
    std::vector<bool> blocked(static_cast<std::size_t>(grid.size()), true);
    for (int cell = 0; cell < grid.size(); ++cell) {
      if (partition.owner_of(cell) != robot) continue;
      blocked[static_cast<std::size_t>(cell)] = false;
      region_cells.push_back(cell);
    }
    const std::vector<bool> connected = reachable_from(Grid(grid.rows(), grid.cols(), blocked), start);
    for (int cell : region_cells) {
      if (!connected[static_cast<std::size_t>(cell)]) {
        return ::testing::AssertionFailure() << "cell " << to_string(grid.cell(cell)) << " of robot " << robot
                                             << " is cut off from its start " << to_string(grid.cell(start));
      }
    }
  }
  return ::testing::AssertionSuccess();
}

/// The largest |area - fair share| over the robots, for maps whose free
/// cells are all reachable from every start.
inline double worst_share_deviation(const Problem& problem, const Partition& partition) {
  const double fair = static_cast<double>(problem.grid().free_count()) / problem.robot_count();
  double worst = 0.0;
  for (int size : partition.area_sizes(problem.robot_count())) worst = std::max(worst, std::abs(size - fair));
  return worst;
}

}  // namespace gridsweep::testing_support
