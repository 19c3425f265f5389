#pragma once

#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/deadline.hpp"
#include "core/grid.hpp"

namespace gridsweep {

/// One robot's sub-area: the cells it must cover and where it starts.
struct SubArea {
  std::vector<int> cells;  ///< cell indices, connected, including start
  int start = 0;           ///< cell index
};

struct IstcParams {
  int supplemental_paths = 8;  ///< N_s: attach points tried per uncovered area
};

/// Improved spanning tree coverage (the paper's Section III-B, DESIGN.md
/// decision 6): circumnavigates a spanning tree of the 2x2 mega-cells that
/// lie wholly inside the sub-area, then covers what it misses with
/// supplemental detours. The path starts at area.start, stays inside the
/// sub-area and visits every one of its cells. It works in a copy of the
/// sub-area's bounding box, so its time and memory scale with the sub-area,
/// not the map, and the path is the same wherever on a map the area lies
/// (at the same parity of row and column).
CoveragePath plan_istc(const Grid& grid, const SubArea& area, const IstcParams& params,
                       const Deadline& deadline);

}  // namespace gridsweep
