#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/deadline.hpp"
#include "core/options.hpp"
#include "core/problem.hpp"
#include "core/refine/area_path.hpp"
#include "core/refine/distance_table.hpp"
#include "core/refine/plan_memo.hpp"

namespace gridsweep::refine_detail {

/// One path request of a batch: robot `robot`'s `cells` at `effort`.
struct PathAsk {
  int robot = 0;
  const std::vector<int>& cells;
  PathEffort effort;
};

/// The asks for the first `count` robots' `cells`, all at `effort`.
std::vector<PathAsk> asks_for_first(const std::vector<std::vector<int>>& cells, int count,
                                    const PathEffort& effort);

/// Plans robots' sub-area paths for one refine call: plan_area_path at the
/// request's turn cost and the robot's speed, answered from the memo when
/// it was asked the same before, and from the candidates the finishing
/// re-plan weighed when they are those it would weigh. Keeps the polishes'
/// distance tables.
class AreaPlanner {
 public:
  AreaPlanner(const Problem& problem, const PlanOptions& options) : problem_(problem), options_(options) {}

  /// Robot r's cost of a path, at the request's turn cost and r's speed.
  PathCost cost_for(int r, const CoveragePath& path) const;
  /// The seed of robot r's polishes.
  std::uint64_t polish_seed(int r) const { return options_.seed + static_cast<std::uint64_t>(r); }

  /// plan_area_path for robot r, from the memo or the weighed candidates
  /// when they answer it.
  PlanMemo::Answer planned(int r, const std::vector<int>& cells, const PathEffort& effort);

  /// planned() for each ask in order, those the memo cannot answer planned
  /// on up to options.threads threads; the memo ends as planned() one
  /// ask after the other would leave it, so the answers and what is
  /// kept do not depend on the thread count. Like a loop that checks
  /// `until` before each ask, no ask is started once it has passed: the
  /// answers are those of the asks done, from the first.
  std::vector<PlanMemo::Answer> planned_all(const std::vector<PathAsk>& asks, const Deadline& until);

  /// The path a move gives robot r: planned the one way `variant` that won
  /// for r before, which keeps a move's price at two cycle merges; or, when
  /// polish_kicks is not kNoPolish, repaired from `before` (r's path until
  /// the move) and polished with that many kicks.
  CoveragePath for_move(int r, const std::vector<int>& cells, const PathVariant& variant,
                        const CoveragePath& before, int polish_kicks);

  /// A move's two paths when neither is polished: the receiver's, and the
  /// donor's only when `wants_donor` holds for the receiver's (as a move
  /// whose receiver finishes too late is dropped unpriced). Each is what
  /// for_move gives without a polish. On two threads, when options.threads
  /// allows and both sub-areas are large enough to pay for a thread, the
  /// donor's is planned beside the receiver's and dropped unkept when not
  /// wanted, so the answers and the memo are those of planning them one
  /// after the other whatever the thread count.
  struct MovePaths {
    CoveragePath receiver;
    std::optional<CoveragePath> donor;
  };
  MovePaths for_move_pair(const PathAsk& receiver, const PathAsk& donor,
                          const std::function<bool(const CoveragePath&)>& wants_donor);

  /// Forgets the weighed candidates; those weighed from now on were
  /// weighed with or without the walks as `walks` says.
  void start_weighing(int robots, bool walks);
  /// plan_area_path for robot r planned afresh (the memo keeps answers
  /// only), its candidates kept for weighed_for.
  AreaPath weigh(int r, const std::vector<int>& cells, const PathEffort& effort);
  /// weigh() for each ask in order, on up to options.threads threads,
  /// stopping at `until` as planned_all does.
  std::vector<PlanMemo::Answer> weigh_all(const std::vector<PathAsk>& asks, const Deadline& until);
  /// The candidates weighed for robot r, when they are those
  /// plan_area_path would weigh for `cells` at `effort` (every variant, the
  /// same walks); null otherwise.
  const std::vector<PathChoice>* weighed_for(int r, const std::vector<int>& cells,
                                             const PathEffort& effort) const;
  /// The path of a candidate weighed for robot r's `cells`.
  CoveragePath rebuilt(int r, const std::vector<int>& cells, const PathChoice& choice) const;

 private:
  AreaPathQuery query(int r, const std::vector<int>& cells, const PathEffort& effort, bool keep_weighed,
                      DistanceCache* tables) const;
  /// plan_area_path for robot r, from the weighed candidates when they
  /// answer it; the memo aside.
  PlanMemo::Answer plan_afresh(int r, const std::vector<int>& cells, const PathEffort& effort,
                               DistanceCache* tables) const;
  /// Whether a batch may plan its asks on several threads: none is
  /// polished, as a polish keeps the distance tables that only the calling
  /// thread may touch.
  bool parallel(const std::vector<PathAsk>& asks) const;
  /// Whether a move's two sub-areas are worth a thread each.
  bool pair_in_parallel(const PathAsk& receiver, const PathAsk& donor) const;

  const Problem& problem_;
  const PlanOptions& options_;
  PlanMemo memo_;
  DistanceCache tables_;
  /// Per robot, the candidates weigh() weighed, and the cells they were
  /// planned for.
  std::vector<std::vector<PathChoice>> weighed_;
  std::vector<std::vector<int>> weighed_cells_;
  bool weighed_walks_ = false;  ///< whether those candidates include the walks
};

}  // namespace gridsweep::refine_detail
