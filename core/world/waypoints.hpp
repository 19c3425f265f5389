#pragma once

#include <vector>

#include "core/grid.hpp"
#include "core/world/map_frame.hpp"

namespace gridsweep {

/// The turning points of a grid path: its first cell, every cell where the
/// direction of travel changes (a reversal included) and its last cell. A
/// one-cell path gives that cell once. Consecutive path cells must be
/// 4-neighbours, as every planned path's are.
std::vector<Cell> turning_points(const std::vector<Cell>& path);

/// The path again from its turning points: each leg between two of them is
/// walked one cell at a time. Throws std::invalid_argument when two
/// consecutive points share neither a row nor a column.
std::vector<Cell> cells_through(const std::vector<Cell>& points);

/// For each point, the heading (radians in the map frame) of the leg that
/// leaves it; the last point keeps the heading of the leg that reaches it,
/// and a lone point faces the map's x axis rotated by the origin's yaw.
std::vector<double> leaving_headings(const MapFrame& frame, const std::vector<Cell>& points);

}  // namespace gridsweep
