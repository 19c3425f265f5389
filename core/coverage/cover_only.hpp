#pragma once

#include "core/coverage/coverage_path.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// Fits a plan made for every free cell to a problem whose cells to cover
/// are fewer: each path keeps the order in which it first visits its cells
/// to cover, consecutive ones joined by a shortest way inside the robot's
/// sub-area where that is shorter than the path's own, and ends at its last
/// cell to cover (a robot with none stays at its start). Each sub-area then
/// shrinks to the cells its path visits, so the skipped cells no path needs
/// are in nobody's area. Sub-areas stay disjoint and connected and keep
/// their starts; no path grows longer.
void fit_to_cover(const Problem& problem, Partition& partition, std::vector<CoveragePath>& paths);

/// The free cells a plan of `problem` can do without: those outside the
/// cells to cover, the starts, and the ways (through cells that need no
/// cover) that join each connected part of them to a part that holds a
/// start. Each way is a shortest one from the parts already joined, so the
/// parts are joined greedily, nearest first. Every cell to cover must be
/// reachable from a start.
std::vector<int> cells_not_needed(const Problem& problem);

}  // namespace gridsweep
