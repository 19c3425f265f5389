#pragma once

#include <optional>

#include "core/grid.hpp"

namespace gridsweep {

/// A position in the map frame, metres (right-handed, ROS REP 103).
struct Point2D {
  double x = 0.0;
  double y = 0.0;
};

/// A pose in the map frame: metres and radians.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Where the coverage grid lies in the map frame. `origin` is the pose of
/// the lower-left corner of the map (map_server and OccupancyGrid
/// convention); the coverage grid keeps the convention of `cells`, so row 0
/// is the top row, the one with the largest y before the origin's rotation.
struct MapFrame {
  double cell_m = 1.0;  ///< side of a coverage cell
  Pose2D origin;
  int rows = 0;
  int cols = 0;
};

/// The centre of a coverage cell in the map frame.
Point2D cell_centre(const MapFrame& frame, Cell cell);

/// The (row, col) a point would have on a coverage grid without bounds:
/// cell_at()'s answer when the point lies inside, and a name for where it
/// lies when it does not.
struct UnboundedCell {
  double row = 0;
  double col = 0;
};
UnboundedCell unbounded_cell(const MapFrame& frame, Point2D point);

/// The coverage cell a point lies in, or nothing when it lies outside the
/// grid. Points on a shared edge belong to the cell above and to the right,
/// so that every point has exactly one cell.
std::optional<Cell> cell_at(const MapFrame& frame, Point2D point);

/// The heading, in radians from the map's x axis, of a step between two
/// neighbouring cells.
double heading(const MapFrame& frame, Cell from, Cell to);

}  // namespace gridsweep
