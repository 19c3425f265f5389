#include "core/refine/budget.hpp"

#include <algorithm>
#include <chrono>

namespace gridsweep::refine_detail {

namespace {

/// The total when options.refine_iterations is 0: iterations per robot,
/// capped by cells re-planned in all (an iteration re-plans two sub-areas),
/// so that small maps converge and the largest maps the service takes stay
/// within a few seconds. It depends on the problem only, never on time.
constexpr int kAutoIterationsPerRobot = 150;
constexpr int kAutoFloor = 200;
constexpr int kAutoExtra = 100;
constexpr double kAutoCellsReplanned = 4.0e6;
/// Search iterations per robot below which only the compact start is searched.
constexpr int kRoomyIterationsPerRobot = 120;
/// Search iterations per free cell from which the plan as given is searched too.
constexpr int kAmpleIterationsPerCell = 2;
/// Each start's own search gets this fraction of the searches' share.
constexpr int kStartShareDivisor = 6;
/// Iterations per robot of single-cell moves after a search on whole blocks.
constexpr int kCellRoundIterationsPerRobot = 10;
/// The balancing round on polished paths: moves per robot, capped by the
/// squared cells they polish in all, as a polish costs about the square
/// of its sub-area's cells.
constexpr int kRebalanceMovesPerRobot = 6;
constexpr double kRebalanceWork = 3.2e6;
/// Iterations per robot kept back from the searches for the passes after
/// them: re-planning, polish, the balancing round on polished paths, turns.
constexpr int kFinishIterationsPerRobot = kRebalanceMovesPerRobot + 4;
/// The finishing passes' share is at most this fraction of the total.
constexpr int kFinishShareDivisor = 4;

double mean_area(const Problem& problem) {
  return std::max(1.0, static_cast<double>(problem.grid().free_count()) / problem.robot_count());
}

int auto_total(const Problem& problem) {
  const int by_cells = static_cast<int>(kAutoCellsReplanned / (2.0 * mean_area(problem)));
  return std::min(kAutoIterationsPerRobot * problem.robot_count() + kAutoExtra,
                  std::max(kAutoFloor, by_cells));
}

int rebalance_moves(const Problem& problem) {
  const double area = mean_area(problem);
  const double by_work = kRebalanceWork / (area * area);
  return static_cast<int>(std::min<double>(kRebalanceMovesPerRobot * problem.robot_count(), by_work));
}

BudgetShares shares_of(const Problem& problem, int total) {
  const int robots = problem.robot_count();
  // The finishing passes keep a share of their own, so a search that uses
  // all it may use is still followed by them.
  const int searches = total - std::min(kFinishIterationsPerRobot * robots, total / kFinishShareDivisor);
  return BudgetShares{.total = total,
                      .searches = searches,
                      .per_start = searches / kStartShareDivisor,
                      .roomy = searches >= kRoomyIterationsPerRobot * robots,
                      .ample = searches >= kAmpleIterationsPerCell * problem.grid().free_count(),
                      .cell_round = kCellRoundIterationsPerRobot * robots,
                      .rebalance_moves = rebalance_moves(problem)};
}

/// The request's deadline, brought forward to options.time_limit_ms from
/// now when that is set; `own_first` says whether it was.
Deadline refine_deadline(const PlanOptions& options, const Deadline& outer, bool& own_first) {
  own_first = false;
  if (options.time_limit_ms <= 0) return outer;
  const auto own = Deadline::Clock::now() + std::chrono::milliseconds(options.time_limit_ms);
  own_first = own < outer.at();
  return Deadline(std::min(own, outer.at()));
}

}  // namespace

Budget::Budget(const Problem& problem, const PlanOptions& options, const Deadline& outer)
    : deadline_(refine_deadline(options, outer, own_limit_first_)),
      shares_(shares_of(problem,
                        options.refine_iterations > 0 ? options.refine_iterations : auto_total(problem))) {}

bool Budget::over(int cap) {
  if (iterations_ >= std::min(shares_.total, cap)) return true;
  return time_up();
}

bool Budget::affords(int n) { return iterations_ + n <= shares_.total && !over(); }

bool Budget::time_up() {
  if (!deadline_.passed()) return false;
  stopped_by_time_ = true;
  return true;
}

}  // namespace gridsweep::refine_detail
