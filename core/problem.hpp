#pragma once

#include <string>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep {

struct Robot {
  std::string id;
  Cell start;
  double speed = 1.0;  ///< cells per unit time
};

/// A grid and the robots that cover it. The constructor refuses what no
/// planner can work with: no robots, empty or duplicate ids, starts outside
/// the grid, on an obstacle or shared, more robots than free cells.
/// Reachability is not required here (see unreachable_cells()).
class Problem {
 public:
  Problem(Grid grid, std::vector<Robot> robots);

  const Grid& grid() const { return grid_; }
  const std::vector<Robot>& robots() const { return robots_; }
  int robot_count() const { return static_cast<int>(robots_.size()); }
  int start_index(int robot) const { return grid_.index(robots_[robot].start); }
  /// The start cells' indices, in robot order.
  std::vector<int> start_indices() const;

  /// Indices of the free cells that no robot can reach (4-neighbourhood).
  std::vector<int> unreachable_cells() const;

 private:
  Grid grid_;
  std::vector<Robot> robots_;
};

}  // namespace gridsweep
