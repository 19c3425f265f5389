#pragma once

#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/lanes/decomposition.hpp"

namespace gridsweep::lanes {

/// One robot's sub-area as the tour sees it.
struct TourArea {
  const Grid& grid;
  const std::vector<int>& cells;  ///< grid indices, connected, holding start
  int start = 0;
  /// The decomposition the lanes come from: a cell's lanes run along its
  /// region's axis (cells outside every region are passed through only).
  const Decomposition& decomposition;
  double turn_cost = 0.0;
};

/// A path from the start through every lane of the area (the maximal runs
/// of its cells inside each region, along that region's axis): each lane
/// swept end to end, the next one the lane whose end is nearest, reached by
/// a shortest way inside the area that goes straight as long as it can.
/// Several first lanes are tried (the nearest, and the outermost ones of
/// the start's region; the nearest alone in sub-areas of over 2048 cells)
/// and the path of least length + turn_cost * turns
/// kept. Every cell of the area is on it; every step is to a 4-adjacent
/// cell of the area.
CoveragePath lane_tour(const TourArea& area);

}  // namespace gridsweep::lanes
