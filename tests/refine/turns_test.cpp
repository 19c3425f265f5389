// Turns of the refinement's paths: cycle merging joins fewest-turns first.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "core/metrics.hpp"
#include "core/refine/area_path.hpp"

namespace gridsweep {
namespace {

using refine_detail::PathEffort;
using refine_detail::PathVariant;

CoveragePath cycles_path(const Grid& grid, const std::vector<int>& cells, int start) {
  return refine_detail::plan_area_path({.grid = grid,
                                        .cells = cells,
                                        .start = start,
                                        .effort = PathEffort{{-1, -1, PathVariant::Kind::kCycles}, false}})
      .path;
}

// A boustrophedon of an h x w rectangle turns 2 (min(h, w) - 1) times; a
// cycle cover opened at its start may cost one more. Joining mid-strip
// instead of at the strips' ends would cost four turns a strip.
TEST(CycleMergingTurns, CoversEvenRectanglesOnceWithBoustrophedonTurns) {
  for (int h = 2; h <= 12; h += 2) {
    for (int w = 2; w <= 20; w += 2) {
      const Grid grid(h, w, std::vector<bool>(static_cast<std::size_t>(h * w), false));
      std::vector<int> cells(static_cast<std::size_t>(h * w));
      for (int i = 0; i < h * w; ++i) cells[static_cast<std::size_t>(i)] = i;
      for (const int start : {0, w - 1, h * w - w, h * w - 1}) {
        const CoveragePath path = cycles_path(grid, cells, start);
        EXPECT_EQ(static_cast<int>(path.cells.size()), h * w) << h << "x" << w << " from " << start;
        EXPECT_LE(count_turns(path), 2 * (std::min(h, w) - 1) + 1) << h << "x" << w << " from " << start;
      }
    }
  }
}

}  // namespace
}  // namespace gridsweep
