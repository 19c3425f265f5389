#pragma once

#include <algorithm>
#include <limits>

#include "core/deadline.hpp"
#include "core/options.hpp"
#include "core/plan.hpp"
#include "core/problem.hpp"

namespace gridsweep::refine_detail {

/// A phase's iteration cap when only the budget's total bounds it.
inline constexpr int kNoCap = std::numeric_limits<int>::max();

/// How the iteration budget is shared out among the pipeline's phases,
/// decided once from the problem and the total.
struct BudgetShares {
  int total = 0;      ///< iterations in all
  int searches = 0;   ///< iterations the searches may reach; the rest is the finishing passes'
  int per_start = 0;  ///< each start's own search, before the best start gets the rest
  /// Whether the budget lets two starts descend far enough to compare;
  /// when not, only the compact start is searched.
  bool roomy = false;
  /// Whether the budget is ample enough to search the plan as given too.
  bool ample = false;
  int cell_round = 0;       ///< single-cell moves after a search on whole blocks
  int rebalance_moves = 0;  ///< moves of the balancing round on polished paths
};

/// The one place that decides how many iterations the refinement gets and
/// how they are shared: the total (options.refine_iterations, or one from
/// the problem alone when that is 0), the shares of the phases, and the
/// time limit. It counts the iterations spent and remembers whether time
/// stopped a phase.
class Budget {
 public:
  Budget(const Problem& problem, const PlanOptions& options, const Deadline& outer);

  const BudgetShares& shares() const { return shares_; }
  int iterations() const { return iterations_; }
  void spend(int n = 1) { iterations_ += n; }
  /// The cap of a phase that may spend `n` more iterations from now.
  int cap_after(int n) const { return iterations_ + n; }

  /// Whether a phase capped at `cap` iterations in all must stop: its cap
  /// or the total is reached, or time is up.
  bool over(int cap = kNoCap);
  /// Whether n more iterations fit the total and time is not up.
  bool affords(int n);
  /// How many of n steps of an iteration each the total still has room
  /// for, from the first: those a loop checking over() before each would
  /// take while time is not up.
  int fitting(int n) const { return std::clamp(shares_.total - iterations_, 0, n); }
  /// Whether time is up, for passes that spend no iterations.
  bool time_up();
  /// Notes that time stopped a phase outside the budget's own checks.
  void note_time_stop() { stopped_by_time_ = true; }
  bool stopped_by_time() const { return stopped_by_time_; }
  /// Which of the two stops time is: options.time_limit_ms when it falls
  /// before the request's deadline, else the deadline.
  RefineStop time_stop() const { return own_limit_first_ ? RefineStop::kTimeLimit : RefineStop::kDeadline; }
  const Deadline& deadline() const { return deadline_; }

 private:
  bool own_limit_first_ = false;
  Deadline deadline_;
  BudgetShares shares_;
  int iterations_ = 0;
  bool stopped_by_time_ = false;
};

}  // namespace gridsweep::refine_detail
