#pragma once

#include <optional>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/options.hpp"
#include "core/partition/partition.hpp"

namespace gridsweep {

/// Per-robot figures, in request order.
struct RobotFigures {
  int area_cells = 0;
  int length = 0;  ///< cells in the path, start and revisits included
  int turns = 0;   ///< 90-degree changes count 1, reversals 2
};

/// What ended the refinement: it converged (its search ran out of moves
/// within its share of the iteration budget, and every finishing pass
/// completed), the iteration budget ran out, options.time_limit_ms passed,
/// or the request's deadline passed (or it was cancelled).
enum class RefineStop { kConverged, kIterationBudget, kTimeLimit, kDeadline };

/// The plan's figures, as DESIGN.md defines them.
struct Metrics {
  int free_cells = 0;  ///< free cells planned for (unreachable ones excluded)
  int robots = 0;
  int llp = 0;  ///< length of the longest path
  int tpt = 0;  ///< total turns over all paths
  int lower_bound = 0;
  double llp_ratio = 0.0;  ///< llp / lower_bound
  long long total_length = 0;
  int unreachable_cells = 0;   ///< free cells left out (options.unreachable = ignore)
  double makespan_cost = 0.0;  ///< max over robots of length + turn_cost * turns
  double makespan_time = 0.0;  ///< max over robots of length / speed
  /// What ended the refinement; none when options.refine is false.
  std::optional<RefineStop> refine_stopped_by;
  int refine_iterations_run = 0;  ///< iterations the refinement spent (RefineStats::iterations)
  /// Whether the first plan was the compact split's rather than
  /// options.partitioner's (refine_searches_partition).
  bool compact_first = false;
};

struct Timings {
  double partition_ms = 0.0;
  double path_ms = 0.0;
  double refine_ms = 0.0;
  double total_ms = 0.0;
};

/// What the planner returns: the partition, one path per robot (request
/// order), and the figures, with the options that produced it.
struct Plan {
  Partition partition;
  std::vector<CoveragePath> paths;
  std::vector<RobotFigures> robots;
  Metrics metrics;
  Timings timings;
  PlanOptions options;
  /// The way the paths were laid out: options.pattern, or under kAuto the
  /// one that won (never kAuto).
  Pattern pattern = Pattern::kSpanningTree;
};

}  // namespace gridsweep
