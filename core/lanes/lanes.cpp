#include "core/lanes/lanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lanes/decomposition.hpp"
#include "core/lanes/sharing.hpp"
#include "core/lanes/tour.hpp"
#include "core/metrics.hpp"
#include "core/refine/area_path.hpp"
#include "core/refine/straighten.hpp"

namespace gridsweep::lanes {

namespace {

/// Free cells above which fewer variants are planned.
constexpr int kLargeMap = 1 << 16;

/// Rewirings straighten may weigh, per cell of a path (as the refinement's).
constexpr int kStraightenPerCell = 64;

/// The piece lengths tried: whole lanes, and pieces of about the side and
/// half the side of a square holding one robot's share, so that shares can
/// be evened out finer than by whole lanes; on large maps the side alone.
std::vector<int> piece_lengths(const Problem& problem) {
  const double share = static_cast<double>(problem.grid().free_count()) / problem.robot_count();
  const int side = std::max(2, static_cast<int>(std::lround(std::sqrt(share))));
  // On large maps each variant costs a second or so: pieces of the side
  // alone, which won on blocks-512-64 (bench/results/2026-12-22-lanes.md).
  if (problem.grid().free_count() > kLargeMap) return {side};
  std::vector<int> out{std::numeric_limits<int>::max() / 2};
  if (problem.robot_count() > 1) {
    out.push_back(side);
    out.push_back(std::max(2, side / 2));
  }
  return out;
}

/// The soonest any paths of these shares can finish: each robot's cells
/// over its speed.
double shares_time(const Problem& problem, const Partition& partition) {
  const std::vector<int> sizes = partition.area_sizes(problem.robot_count());
  double worst = 0.0;
  for (int r = 0; r < problem.robot_count(); ++r) {
    worst = std::max(
        worst, sizes[static_cast<std::size_t>(r)] / problem.robots()[static_cast<std::size_t>(r)].speed);
  }
  return worst;
}

/// The variant's plan; none when its shares alone take `beat` or longer.
std::optional<LanePlan> plan_one(const Problem& problem, const Decomposition& d, const ShareParams& share,
                                 double beat, const Deadline& deadline) {
  const double turn_cost = share.turn_cost;
  LanePlan out;
  out.partition = share_lanes(problem, d, share, deadline);
  if (shares_time(problem, out.partition) >= beat) return std::nullopt;
  for (int r = 0; r < problem.robot_count(); ++r) {
    deadline.check();
    const std::vector<int> cells = out.partition.cells_of(r);
    out.paths.push_back(lane_tour({problem.grid(), cells, problem.start_index(r), d, turn_cost}));
  }
  return out;
}

/// Each robot's path straightened (same length, fewer turns), then
/// replaced by the refinement's best path for its sub-area (cycle merging,
/// the rotation walk) where that finishes sooner, or as soon with fewer
/// turns: the sub-areas stay, no robot finishes later. Done on the chosen
/// plan only: straightening every candidate cost more than the rest.
void improve_paths(const Problem& problem, double turn_cost, LanePlan& plan, const Deadline& deadline) {
  for (int r = 0; r < problem.robot_count(); ++r) {
    deadline.check();
    CoveragePath& tour = plan.paths[static_cast<std::size_t>(r)];
    refine_detail::straighten(
        tour, static_cast<std::int64_t>(kStraightenPerCell) * static_cast<std::int64_t>(tour.cells.size()));
    const double speed = problem.robots()[static_cast<std::size_t>(r)].speed;
    const std::vector<int> cells = plan.partition.cells_of(r);
    refine_detail::AreaPath other = refine_detail::plan_area_path({.grid = problem.grid(),
                                                                   .cells = cells,
                                                                   .start = problem.start_index(r),
                                                                   .turn_cost = turn_cost,
                                                                   .speed = speed});
    CoveragePath& path = plan.paths[static_cast<std::size_t>(r)];
    if (refine_detail::better(refine_detail::cost_of(other.path, turn_cost, speed),
                              refine_detail::cost_of(path, turn_cost, speed))) {
      path = std::move(other.path);
    }
  }
}

}  // namespace

double finish_time(const Problem& problem, const std::vector<CoveragePath>& paths, double turn_cost) {
  double worst = 0.0;
  for (int r = 0; r < problem.robot_count(); ++r) {
    const CoveragePath& path = paths[static_cast<std::size_t>(r)];
    const double cost = static_cast<double>(path.cells.size()) + turn_cost * count_turns(path);
    worst = std::max(worst, cost / problem.robots()[static_cast<std::size_t>(r)].speed);
  }
  return worst;
}

std::optional<LanePlan> plan_lanes(const Problem& problem, double turn_cost, const Deadline& deadline,
                                   double beat) {
  const Grid& grid = problem.grid();
  std::vector<bool> cells(static_cast<std::size_t>(grid.size()), false);
  for (int i = 0; i < grid.size(); ++i) cells[static_cast<std::size_t>(i)] = grid.is_free(i);
  std::optional<LanePlan> best;
  double best_time = std::numeric_limits<double>::infinity();
  for (const Axis axis : {Axis::kRows, Axis::kColumns}) {
    const Decomposition d = decompose(grid, cells, axis);
    for (const int piece_length : piece_lengths(problem)) {
      for (const bool start_alone : {false, true}) {
        for (const bool lanes_first : {true, false}) {
          std::optional<LanePlan> candidate =
              plan_one(problem, d, {turn_cost, piece_length, start_alone, lanes_first},
                       std::min(beat, best_time), deadline);
          if (!candidate) continue;
          const double time = finish_time(problem, candidate->paths, turn_cost);
          if (time < best_time) {
            best_time = time;
            best = std::move(candidate);
          }
        }
      }
    }
  }
  if (best) improve_paths(problem, turn_cost, *best, deadline);
  return best;
}

}  // namespace gridsweep::lanes
