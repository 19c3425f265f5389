#pragma once

#include "core/deadline.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// A geodesic Voronoi split with an additive weight per robot, tuned until
/// each sub-area's share of the free cells matches the robot's fair share
/// (`fair_shares`), then evened out along chains of sub-areas
/// (`even_out`): a cell goes to the robot with the least BFS distance from
/// its start plus weight, and every sub-area is connected and holds its
/// start. The shapes are compact, unlike a region grown cell by cell, which
/// is what the refinement wants to start a search from. Weights alone leave
/// sizes far apart on maps of rooms (a weight moves a boundary a whole
/// diagonal of cells at a time, and a doorway lets a sub-area spill into a
/// room at once), which the chains mend. Cells no start reaches are left
/// kNoOwner. Each of the weights' rounds (200, fewer on maps of over a
/// million cells) is one pass over the map,
/// whatever the number of robots.
/// Anytime: when the deadline passes (checked every round and every chain)
/// it returns the best split so far; it throws DeadlineExceeded only when
/// the deadline has passed before the plain split is made.
Partition partition_balanced_voronoi(const Problem& problem, const Deadline& deadline);

}  // namespace gridsweep
