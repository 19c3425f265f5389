#pragma once

#include "core/deadline.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// A geodesic Voronoi split with an additive weight per robot, tuned until
/// each sub-area's share of the free cells matches the robot's share of the
/// fleet's speed: a cell goes to the robot with the least BFS distance from
/// its start plus weight. Every sub-area is connected and holds its start
/// (each is a BFS tree rooted there). The shapes are compact, unlike a
/// region grown cell by cell, which is what the refinement wants to start
/// a search from. Sizes are not exact (the refinement evens them): a
/// weight moves a boundary a whole diagonal of cells at a time, and a
/// doorway lets a sub-area spill into a room at once. Cells no start reaches are left kNoOwner. Each of
/// its 200 rounds is one pass over the map, whatever the number of robots.
/// Throws DeadlineExceeded when the deadline passes (checked every round).
Partition partition_balanced_voronoi(const Problem& problem, const Deadline& deadline);

}  // namespace gridsweep
