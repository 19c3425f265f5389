#pragma once

#include "core/deadline.hpp"
#include "core/options.hpp"
#include "core/plan.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// What one refinement run did, for tests and benchmarks.
struct RefineStats {
  int iterations = 0;  ///< re-planned candidates, the unit of refine_iterations
  int accepted = 0;    ///< candidates that replaced the current plan
  RefineStop stopped_by = RefineStop::kConverged;
  int turns_straightened = 0;  ///< turns the last pass took out at the same lengths
  double start_objective = 0.0;
  double end_objective = 0.0;

  /// Whether the time limit or the deadline ended it, so that the plan
  /// depends on timing.
  bool stopped_by_time() const {
    return stopped_by == RefineStop::kTimeLimit || stopped_by == RefineStop::kDeadline;
  }
};

/// What the partition of the plan handed to refine() is.
enum class GivenPartition {
  kPartitioner,  ///< options.partitioner's
  kCompact,      ///< the compact split (partition_balanced_voronoi)
};

/// Whether refine() searches from the partition it is given (as given or
/// squared up) for this problem and options. When not (budgets too small
/// for more than one start: large maps), it searches its own compact split
/// alone, and the given plan serves only as the answer should nothing
/// better be found: the caller may then hand it the compact split's plan
/// (GivenPartition::kCompact) instead of making options.partitioner's.
bool refine_searches_partition(const Problem& problem, const PlanOptions& options);

/// The refinement stage after partition + path planning (issue 7). It
/// re-plans each sub-area with the best of several path planners, then
/// moves boundary cells from robots that finish later to adjacent robots
/// that finish sooner, re-planning only the two paths a move changes; last,
/// it rewires every path where that saves turns at the same length.
///
/// The objective is the time to finish, max over robots of
/// (length + turn_cost * turns) / speed; it never rises above the one of
/// `plan` (with turn_cost 0 and every speed 1 that is llp). Every sub-area
/// stays connected and holds its start. Deterministic for a given
/// options.seed and iteration budget, as long as neither options.time_limit_ms
/// nor the deadline is what stops it (stats.stopped_by says what did).
/// Does not throw DeadlineExceeded: when the deadline passes it returns the
/// best plan found so far; an already passed deadline returns `plan` as is.
/// Returns partition and paths; the caller recomputes the metrics.
Plan refine(const Problem& problem, const Plan& plan, const PlanOptions& options, const Deadline& deadline,
            RefineStats* stats = nullptr, GivenPartition given = GivenPartition::kPartitioner);

}  // namespace gridsweep
