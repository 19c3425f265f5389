#include "core/planner.hpp"

#include <chrono>
#include <limits>
#include <optional>

#include "core/coverage/cover_only.hpp"
#include "core/coverage/istc.hpp"
#include "core/lanes/lanes.hpp"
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

/// What checking a plan and handing it over cost, in searches over the
/// map: the metrics' and the validation's (about two), and the caller
/// writing the answer, every cell of the map and of the paths (about ten,
/// measured on a 2048x2048 map with 1024 robots).
constexpr int kHandOverPasses = 12;

/// The deadline for the planning itself: `deadline` brought forward by
/// the time the plan's checks and hand-over take, `one_pass` a search.
Deadline before_hand_over(const Deadline& deadline, Clock::duration one_pass) {
  if (deadline.at() == Deadline::Clock::time_point::max()) return deadline;
  return deadline.sooner(deadline.at() - kHandOverPasses * one_pass);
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

/// Unreachable cells to cover become obstacles when the client said to
/// ignore them, and so do unreachable cells that need no cover (no robot
/// could go there, and none has to), so that every stage after this sees a
/// fully reachable problem.
std::optional<Problem> without_unreachable(const Problem& problem, const std::vector<int>& unreachable,
                                           UnreachablePolicy policy) {
  std::vector<int> skipped = problem.unreachable_skipped_cells();
  if (unreachable.empty() && skipped.empty()) return std::nullopt;
  if (!unreachable.empty() && policy == UnreachablePolicy::kReject)
    throw UnreachableCells(unreachable.size(), problem.grid().cell(unreachable.front()));
  skipped.insert(skipped.end(), unreachable.begin(), unreachable.end());
  return Problem(problem.grid().with_blocked(skipped), problem.robots(), problem.no_cover());
}

/// The partition, paths and refinement of a problem whose free cells are
/// all to cover, from spanning trees.
Plan plan_spanning_tree(const Problem& problem, const PlanOptions& options, const Deadline& deadline,
                        Clock::time_point t0) {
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
  out.metrics.compact_first = compact_first;
  if (options.refine) {
    out.metrics.refine_stopped_by = refined.stopped_by;
    out.metrics.refine_iterations_run = refined.iterations;
  }
  return out;
}

/// Thrown when a plan in lanes cannot finish sooner than the plan it is
/// weighed against (plan_lanes' `beat`).
struct LanesCannotWin {};

/// The same in lanes (core/lanes/); the partitioner and the refinement
/// play no part. Throws LanesCannotWin when no plan can finish before `beat`.
Plan plan_in_lanes(const Problem& problem, const PlanOptions& options, const Deadline& deadline,
                   double beat = std::numeric_limits<double>::infinity()) {
  const auto t1 = Clock::now();
  std::optional<lanes::LanePlan> planned = lanes::plan_lanes(problem, options.turn_cost, deadline, beat);
  if (!planned) throw LanesCannotWin{};
  Plan out;
  out.options = options;
  out.pattern = Pattern::kLanes;
  out.partition = std::move(planned->partition);
  out.paths = std::move(planned->paths);
  out.timings.path_ms = ms_since(t1);
  return out;
}

/// A problem whose free cells are all to cover, planned in `pattern`
/// (kSpanningTree or kLanes).
Plan plan_every_free_cell(const Problem& problem, const PlanOptions& options, Pattern pattern,
                          const Deadline& deadline, Clock::time_point t0) {
  if (pattern == Pattern::kLanes) return plan_in_lanes(problem, options, deadline);
  return plan_spanning_tree(problem, options, deadline, t0);
}

/// A plan of the free cells of `over`, cut down to the cells to cover of
/// `problem` (fit_to_cover), with its figures.
Plan cut_down(const Problem& problem, const Problem& over, const PlanOptions& options, Pattern pattern,
              const Deadline& deadline, Clock::time_point t0) {
  Plan out = plan_every_free_cell(over, options, pattern, deadline, t0);
  const auto t1 = Clock::now();
  fit_to_cover(problem, out.partition, out.paths);
  out.timings.path_ms += ms_since(t1);
  compute_metrics(problem, out);
  return out;
}

bool shorter(const Plan& a, const Plan& b) {
  if (a.metrics.llp != b.metrics.llp) return a.metrics.llp < b.metrics.llp;
  return a.metrics.tpt < b.metrics.tpt;
}

/// Cells that need no cover are passable. Two plans are made and the
/// shorter kept (then the one with fewer turns): one over the cells to
/// cover and the ways that join them to the starts (cells_not_needed
/// blocked), whose partition balances the cells to cover, and one over
/// every free cell, whose sub-areas are rounder; each is cut down to the
/// cells to cover. Neither wins everywhere; see docs/decisions/0009. The
/// first may take half the time left; when it misses that, the second
/// alone is kept, and when the second misses the deadline, the first.
Plan plan_to_cover(const Problem& problem, const PlanOptions& options, Pattern pattern,
                   const Deadline& deadline, Clock::time_point t0) {
  std::optional<Plan> joined;
  const Deadline half =
      deadline.at() == Deadline::Clock::time_point::max()
          ? deadline
          : deadline.sooner(Deadline::Clock::now() + (deadline.at() - Deadline::Clock::now()) / 2);
  try {
    const Problem needed(problem.grid().with_blocked(cells_not_needed(problem)), problem.robots());
    joined = cut_down(problem, needed, options, pattern, half, t0);
  } catch (const DeadlineExceeded&) {
    if (deadline.passed()) throw;
  }
  try {
    Plan every = cut_down(problem, Problem(problem.grid(), problem.robots()), options, pattern, deadline, t0);
    if (!joined || shorter(every, *joined)) return every;
  } catch (const DeadlineExceeded&) {
    if (!joined) throw;
  }
  return std::move(*joined);
}

/// The plan of `problem` in `pattern` (kSpanningTree or kLanes), with its figures.
Plan plan_in(const Problem& problem, const PlanOptions& options, Pattern pattern, const Deadline& deadline,
             Clock::time_point t0) {
  Plan out = problem.covers_every_free_cell() ? plan_every_free_cell(problem, options, pattern, deadline, t0)
                                              : plan_to_cover(problem, options, pattern, deadline, t0);
  compute_metrics(problem, out);
  return out;
}

/// Under Pattern::kAuto, both plans, the one in lanes kept only when it
/// finishes strictly sooner (so today's plan stays on a tie), and only
/// when it is ready by the deadline. Without the refinement the plan is
/// the paper's (options.refine false promises that), so lanes are not
/// weighed then; nor at turn cost 0, where the objective is length alone
/// and lanes' tours, which balance worse, lost on every bench request
/// while they cost the default plan up to a second on the largest maps
/// (docs/decisions/0012).
Plan plan_auto(const Problem& problem, const PlanOptions& options, const Deadline& deadline,
               Clock::time_point t0) {
  Plan tree = plan_in(problem, options, Pattern::kSpanningTree, deadline, t0);
  if (!options.refine || options.turn_cost <= 0.0) return tree;
  const double tree_time = lanes::finish_time(problem, tree.paths, options.turn_cost);
  try {
    // With every free cell to cover, lanes whose shares alone take as long
    // as the tree's plan are not toured (plan_lanes' `beat`); a plan cut
    // down to fewer cells to cover may be shorter than its shares, so
    // there every plan in lanes is made.
    Plan in_lanes = problem.covers_every_free_cell()
                        ? plan_in_lanes(problem, options, deadline, tree_time)
                        : plan_in(problem, options, Pattern::kLanes, deadline, t0);
    compute_metrics(problem, in_lanes);
    if (lanes::finish_time(problem, in_lanes.paths, options.turn_cost) < tree_time) {
      in_lanes.timings.partition_ms = tree.timings.partition_ms;
      in_lanes.timings.refine_ms = tree.timings.refine_ms;
      return in_lanes;
    }
  } catch (const DeadlineExceeded&) {
    // The plan from spanning trees is ready: the lanes are what missed.
  } catch (const LanesCannotWin&) {
    // Today's plan stays.
  }
  return tree;
}

}  // namespace

Plan plan(const Problem& requested, const PlanOptions& options, const Deadline& deadline) {
  const auto t0 = Clock::now();
  const std::vector<int> unreachable = requested.unreachable_cells();
  const Deadline work_until = before_hand_over(deadline, Clock::now() - t0);
  const std::optional<Problem> reduced = without_unreachable(requested, unreachable, options.unreachable);
  const Problem& problem = reduced ? *reduced : requested;

  Plan out = options.pattern == Pattern::kAuto ? plan_auto(problem, options, work_until, t0)
                                               : plan_in(problem, options, options.pattern, work_until, t0);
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
