#pragma once

#include <random>

#include "core/grid.hpp"
#include "core/problem.hpp"
#include "core/refine/area_path.hpp"
#include "core/refine/area_planner.hpp"
#include "core/refine/blocks.hpp"
#include "core/refine/budget.hpp"
#include "core/refine/hand_over.hpp"

namespace gridsweep::refine_detail {

/// How one phase of the search moves cells and plans paths, given to every
/// move as an argument (phases never toggle shared state).
struct SearchMode {
  int parity = kSingleCells;     ///< block alignment moves keep whole
  int polish_kicks = kNoPolish;  ///< unless kNoPolish, moves repair and polish their paths
  int cap = kNoCap;              ///< the phase stops once the iterations reach this
};

/// The robot index where there is none.
inline constexpr int kNoRobot = -1;

/// The chain move that failed last, which is not tried again until some
/// move changed the plan: the retries would burn the budget on the same
/// dead end.
struct FailedChain {
  static constexpr long long kNever = -1;
  long long at_commit = kNever;  ///< MoveCounts::committed when it failed
  int robot = kNoRobot;          ///< the robot it started from
};

/// What the moves of a search have done, for the stats and for the chain
/// moves' retry rule.
struct MoveCounts {
  int accepted = 0;            ///< candidates that replaced the current plan
  long long committed = 0;     ///< moves that changed the plan
  int turns_straightened = 0;  ///< turns the last pass took out at the same lengths
};

/// What every phase of one refine call shares: the problem, the budget,
/// the path planner with its memo, the seeded random numbers (one stream,
/// drawn in the pipeline's order) and the cell picker's marks.
struct SearchContext {
  const Problem& problem;
  Budget budget;
  AreaPlanner planner;
  CellPicker picker;
  std::mt19937_64 rng;
  MoveCounts counts = {};
  FailedChain failed_chain = {};

  const Grid& grid() const { return problem.grid(); }
  int robots() const { return problem.robot_count(); }
  double speed(int r) const { return problem.robots()[static_cast<std::size_t>(r)].speed; }
};

}  // namespace gridsweep::refine_detail
