#pragma once

#include <vector>

#include "core/deadline.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// Evens sub-area sizes out towards targets (one per robot, summing to the
/// cells owned) by moving cells along chains of neighbouring sub-areas: the
/// sub-area furthest over its target starts a chain, found by the fewest
/// hops between neighbouring sub-areas, to one under its target; each
/// sub-area on the chain gives its successor about as many cells as it got,
/// so many robots are balanced by one chain, not a pair at a time.
///
/// A sub-area gives the cells nearest the receiver first, and only cells
/// whose loss keeps it connected by the 3x3 test, never its start: every
/// sub-area stays connected and holds its start, and boundaries move a layer
/// at a time, which keeps shapes compact. Ends when no sub-area is more than
/// one cell over its target, when no chain can move a cell, or after a cap
/// of chains proportional to the robots. Cells of kNoOwner stay so.
/// Every chain leaves a valid partition, so when the deadline passes
/// (checked every chain) it stops there and does not throw.
/// Each robot's fair share of cells: the cells of the connected part of the
/// partition's owned cells that its start is in, shared out among the robots
/// starting there in proportion to their weights (one per robot, > 0).
/// Every start must be owned.
std::vector<double> fair_shares(const Problem& problem, const Partition& partition,
                                const std::vector<double>& weights);
/// Fair shares in proportion to the robots' speeds.
std::vector<double> fair_shares(const Problem& problem, const Partition& partition);

void even_out(const Problem& problem, Partition& partition, const std::vector<double>& targets,
              const Deadline& deadline);

}  // namespace gridsweep
