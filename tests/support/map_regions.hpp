#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep::testing_support {

/// "r" and the number: the robot ids of drawn and generated maps.
std::string numbered_robot_id(int number);

/// The free cells 4-connected to `from` (itself included), in the order a
/// breadth-first walk meets them, neighbours in Grid::free_neighbours order.
std::vector<int> free_region_walk(const Grid& grid, int from);

/// free_region_walk as a mask over the cell indices.
std::vector<bool> reachable_from(const Grid& grid, int from);

/// The largest 4-connected region of free cells (on a tie the one holding
/// the lowest cell index), in free_region_walk order from its lowest cell;
/// empty when no cell is free. The generated maps keep only this region, so
/// that every free cell is reachable from every start.
std::vector<int> largest_free_region(const Grid& grid);

/// A rows x cols grid whose cells are obstacles with about `blocked_percent`
/// percent chance each, drawn from `rng` (one draw a cell, row by row).
Grid random_obstacle_grid(std::mt19937_64& rng, int rows, int cols, int blocked_percent);

/// The largest free region of a random_obstacle_grid drawn from `seed`,
/// ascending, with a start drawn from it after the grid.
struct RandomArea {
  Grid grid;
  std::vector<int> cells;
  int start = 0;
};
RandomArea random_area(std::uint64_t seed, int rows, int cols, int blocked_percent);

/// The grid with every cell outside `region` blocked.
Grid only_region(const Grid& grid, const std::vector<int>& region);

}  // namespace gridsweep::testing_support
