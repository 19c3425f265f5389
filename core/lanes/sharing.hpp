#pragma once

#include <vector>

#include "core/deadline.hpp"
#include "core/lanes/decomposition.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep::lanes {

/// How the regions are shared out.
struct ShareParams {
  double turn_cost = 0.0;  ///< cells a turn costs
  /// Lanes longer than this are cut into nearly equal pieces, the units a
  /// share is made of; a lane holding two starts is cut between them too.
  int piece_length = 1 << 30;
  /// A start is a piece of its own, so that the rest of its lane may go to
  /// another robot (a start on a share's edge no longer pins the lane).
  bool start_alone = false;
  /// A share grows along its own lanes before it takes lanes beside them
  /// (bands); false: both alike, nearest the start first (rounder shares,
  /// which pin their neighbours less).
  bool lanes_first = true;
};

/// Shares the lanes of `decomposition` (every free cell of `problem`, all
/// reachable) out among the robots. Each share grows from its start's
/// piece, the robot that would finish soonest taking the next piece, and
/// pieces that go on its own lanes first, then lanes beside its own in the
/// same region; then pieces move from the robot that would finish last to
/// a neighbour while that makes the later of the two finish sooner. The
/// time of a share is estimated as (cells + turn_cost * 2 * (runs - 1)) /
/// speed, runs the lanes' pieces it holds, neighbours on a lane counted as
/// one. Every share is connected and holds its start; every cell is owned.
Partition share_lanes(const Problem& problem, const Decomposition& decomposition, const ShareParams& params,
                      const Deadline& deadline);

}  // namespace gridsweep::lanes
