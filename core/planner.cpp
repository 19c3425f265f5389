#include "core/planner.hpp"

#include <chrono>
#include <optional>

#include "core/coverage/istc.hpp"
#include "core/metrics.hpp"
#include "core/partition/balanced_voronoi.hpp"
#include "core/partition/darp.hpp"
#include "core/partition/redistribute.hpp"
#include "core/partition/rpep.hpp"
#include "core/partition/voronoi.hpp"
#include "core/refine/refine.hpp"
#include "core/validate.hpp"

namespace gridsweep {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The deadline a third of the way from now to `deadline` (itself when it
/// never passes), keeping its cancellation.
Deadline a_third_of(const Deadline& deadline) {
  if (deadline.at() == Deadline::Clock::time_point::max()) return deadline;
  const auto now = Deadline::Clock::now();
  return deadline.sooner(now + (deadline.at() - now) / 3);
}

Partition make_partition(const Problem& problem, const PlanOptions& options, const Deadline& deadline) {
  switch (options.partitioner) {
    case PartitionerKind::kRpep: {
      Partition partition = partition_rpep(problem, {options.k1, options.k2}, deadline);
      redistribute(problem, partition, deadline);
      return partition;
    }
    case PartitionerKind::kDarp: return partition_darp(problem, options.darp, options.seed, deadline);
    case PartitionerKind::kVoronoi: return partition_voronoi(problem, deadline);
  }
  throw std::logic_error("unknown partitioner");
}

std::vector<CoveragePath> plan_paths(const Problem& problem, const Partition& partition,
                                     const PlanOptions& options, const Deadline& deadline) {
  // Every sub-area's cells in index order (what Partition::cells_of gives),
  // sorted out in one pass over the map rather than one pass per robot.
  std::vector<SubArea> areas(problem.robots().size());
  for (int r = 0; r < problem.robot_count(); ++r)
    areas[static_cast<std::size_t>(r)].start = problem.start_index(r);
  for (int i = 0; i < static_cast<int>(partition.owner.size()); ++i) {
    const int r = partition.owner_of(i);
    if (r >= 0 && r < problem.robot_count()) areas[static_cast<std::size_t>(r)].cells.push_back(i);
  }
  std::vector<CoveragePath> paths;
  paths.reserve(areas.size());
  for (const SubArea& area : areas) {
    paths.push_back(plan_istc(problem.grid(), area, {options.supplemental_paths}, deadline));
  }
  return paths;
}

/// Unreachable free cells become obstacles when the client said to ignore
/// them, so that every stage after this sees a fully reachable problem.
std::optional<Problem> without_unreachable(const Problem& problem, const std::vector<int>& unreachable,
                                           UnreachablePolicy policy) {
  if (unreachable.empty()) return std::nullopt;
  switch (policy) {
    case UnreachablePolicy::kReject:
      throw UnreachableCells(unreachable.size(), problem.grid().cell(unreachable.front()));
    case UnreachablePolicy::kIgnore:
      return Problem(problem.grid().with_blocked(unreachable), problem.robots());
  }
  return std::nullopt;
}

}  // namespace

Plan plan(const Problem& requested, const PlanOptions& options, const Deadline& deadline) {
  const auto t0 = Clock::now();
  const std::vector<int> unreachable = requested.unreachable_cells();
  const std::optional<Problem> reduced = without_unreachable(requested, unreachable, options.unreachable);
  const Problem& problem = reduced ? *reduced : requested;

  Plan out;
  out.options = options;
  // A refinement that will search its compact split alone (large maps)
  // gets that split as its first plan, instead of a partition it would
  // only keep as a fallback. The split is anytime: it may spend a third of
  // the time left, so that its paths and a search still fit before the
  // deadline.
  const bool compact_first = options.refine && !refine_searches_partition(problem, options);
  out.partition = compact_first ? partition_balanced_voronoi(problem, a_third_of(deadline))
                                : make_partition(problem, options, deadline);
  out.timings.partition_ms = ms_since(t0);

  // The compact split's paths are the refinement's to plan (its planners
  // cut each sub-area out of the map); a path stage over the whole map for
  // each robot would only be planned again.
  const auto t1 = Clock::now();
  if (!compact_first) out.paths = plan_paths(problem, out.partition, options, deadline);
  out.timings.path_ms = ms_since(t1);

  RefineStats refined;
  if (options.refine) {
    const auto t2 = Clock::now();
    out = refine(problem, out, options, deadline, &refined,
                 compact_first ? GivenPartition::kCompact : GivenPartition::kPartitioner);
    out.timings.refine_ms = ms_since(t2);
  }

  compute_metrics(problem, out);
  out.metrics.compact_first = compact_first;
  if (options.refine) {
    out.metrics.refine_stopped_by = refined.stopped_by;
    out.metrics.refine_iterations_run = refined.iterations;
  }
  out.metrics.unreachable_cells = static_cast<int>(unreachable.size());
  const std::vector<Violation> violations = validate(problem, out);
  if (!violations.empty()) {
    throw InvalidPlan("planner produced an invalid plan (" + violations.front().rule +
                      "): " + violations.front().message);
  }
  out.timings.total_ms = ms_since(t0);
  return out;
}

}  // namespace gridsweep
