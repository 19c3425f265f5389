#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/deadline.hpp"
#include "core/partition/partition.hpp"
#include "core/problem.hpp"

namespace gridsweep::lanes {

/// A plan in lanes: the sub-areas and one path per robot (request order).
struct LanePlan {
  Partition partition;
  std::vector<CoveragePath> paths;
};

/// Plans `problem` (every free cell to cover, all reachable) in lanes:
/// decompose (decomposition.hpp), share (sharing.hpp), one tour a robot
/// (tour.hpp), each path then straightened where that saves turns at the
/// same length. Decompositions by row runs and by column runs, pieces of
/// several lengths (one on maps over 2^16 free cells), with and without
/// each start a piece alone, shares grown along their lanes first or
/// round their starts, are each planned; the plan that finishes soonest,
/// max over robots of (length + turn_cost * turns) / speed, is kept.
/// Deterministic; throws DeadlineExceeded when the deadline passes.
///
/// `beat`: only a plan that finishes strictly sooner is of use. A variant
/// whose shares alone take that long (a path is as long as its cells at
/// least) gets no tours, and when no variant can beat it the answer is
/// none. Planning in lanes beside another plan so costs little where it
/// cannot win.
std::optional<LanePlan> plan_lanes(const Problem& problem, double turn_cost, const Deadline& deadline,
                                   double beat = std::numeric_limits<double>::infinity());

/// max over robots of (length + turn_cost * turns) / speed.
double finish_time(const Problem& problem, const std::vector<CoveragePath>& paths, double turn_cost);

}  // namespace gridsweep::lanes
