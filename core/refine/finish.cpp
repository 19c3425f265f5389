#include "core/refine/finish.hpp"

#include <cstdint>
#include <utility>
#include <vector>

#include "core/refine/balance.hpp"
#include "core/refine/straighten.hpp"
#include "core/refine/walk_polish.hpp"

namespace gridsweep::refine_detail {

namespace {

/// Kicks of the iterated local search that shortens each final path, and
/// of each path a move of the balancing round on polished paths repairs
/// (fewer, as each move pays for two).
constexpr int kPolishKicks = 120;
constexpr int kRebalanceKicks = 15;
/// Rewirings straighten may weigh per cell of a path: a bound for paths
/// of thousands of cells, which need a few dozen, above what the paths of
/// small maps need.
constexpr std::int64_t kStraightenWorkPerCell = 64;

/// Per robot, whether polish_latest polished its path.
using Polished = std::vector<char>;

/// Robot r's sub-area planned again at `effort`, as `planned`; the path
/// replaces r's when better_within(..., effort.turns_within) says so
/// (plain better() when turns_within is 0). One iteration.
void adopt(SearchContext& ctx, SearchState& s, int r, const PathEffort& effort, PlanMemo::Answer planned) {
  ctx.budget.spend();
  const auto i = static_cast<std::size_t>(r);
  s.variant[i] = planned.chosen;
  const PathCost cost = ctx.planner.cost_for(r, planned.path);
  if (better_within(cost, s.cost[i], effort.turns_within)) {
    s.paths[i] = std::move(planned.path);
    s.cost[i] = cost;
    ++ctx.counts.accepted;
  }
}

/// adopt() of robot r's sub-area planned again at `effort`.
void replan(SearchContext& ctx, SearchState& s, int r, const PathEffort& effort) {
  adopt(ctx, s, r, effort, ctx.planner.planned(r, s.cells[static_cast<std::size_t>(r)], effort));
}

/// adopt() of the first robots' sub-areas planned again at `effort`, as
/// many as the budget affords, until time is up, like a loop checking
/// budget.over() before each robot; with `weigh`, every candidate is kept
/// for the passes after (AreaPlanner::weigh). The robots are planned on
/// options.threads threads, then adopted in order.
void replan_first(SearchContext& ctx, SearchState& s, const PathEffort& effort, bool weigh) {
  const int count = ctx.budget.fitting(ctx.robots());
  if (count == 0 || ctx.budget.time_up()) return;
  const std::vector<PathAsk> asks = asks_for_first(s.cells, count, effort);
  std::vector<PlanMemo::Answer> planned = weigh ? ctx.planner.weigh_all(asks, ctx.budget.deadline())
                                                : ctx.planner.planned_all(asks, ctx.budget.deadline());
  if (static_cast<int>(planned.size()) < count) ctx.budget.note_time_stop();
  for (std::size_t i = 0; i < planned.size(); ++i)
    adopt(ctx, s, static_cast<int>(i), effort, std::move(planned[i]));
}

/// replan() without a polish, answered from the candidates the finishing
/// re-plan weighed when they are those `effort` would weigh: the same
/// choice, with one candidate planned instead of all of them. False when
/// it cannot.
bool replan_from_weighed(SearchContext& ctx, SearchState& s, int r, const PathEffort& effort) {
  const auto i = static_cast<std::size_t>(r);
  const std::vector<PathChoice>* candidates = ctx.planner.weighed_for(r, s.cells[i], effort);
  if (candidates == nullptr) return false;
  ctx.budget.spend();
  const PathChoice* best = best_choice(*candidates, effort.turns_within);
  s.variant[i] = best->variant;
  if (better_within(best->cost, s.cost[i], effort.turns_within)) {
    s.paths[i] = ctx.planner.rebuilt(r, s.cells[i], *best);
    s.cost[i] = ctx.planner.cost_for(r, s.paths[i]);
    ++ctx.counts.accepted;
  }
  return true;
}

/// Whether the finishing re-plans try matched cycles and the rotation
/// walk too: on sub-areas too large to polish they cost seconds on the
/// largest maps and win little over cycle merging.
bool walks_worth_it(const SearchContext& ctx) {
  return ctx.grid().free_count() <= kMaxPolishCells * ctx.robots();
}

/// improve_paths with every variant, each robot's candidates kept for
/// turn_less and the polish.
void weigh_paths(SearchContext& ctx, SearchState& s) {
  const PathEffort effort{.variant = kEveryVariant, .walks = walks_worth_it(ctx)};
  ctx.planner.start_weighing(ctx.robots(), effort.walks);
  replan_first(ctx, s, effort, true);
}

/// The latest robot's path is shortened by an iterated local search,
/// then the next latest one's, until the latest robot is one already
/// polished: the others finish sooner anyway, and keep paths that turn
/// less.
Polished polish_latest(SearchContext& ctx, SearchState& s) {
  Polished polished(static_cast<std::size_t>(ctx.robots()), 0);
  for (;;) {
    if (ctx.budget.over()) return polished;
    int r = 0;
    for (int q = 1; q < ctx.robots(); ++q) {
      if (s.time_of(q) > s.time_of(r)) r = q;
    }
    const auto i = static_cast<std::size_t>(r);
    if (polished[i] != 0) return polished;
    polished[i] = 1;
    replan(ctx, s, r,
           PathEffort{.variant = kEveryVariant,
                      .walks = true,
                      .turns_within = 0.0,
                      .polish_kicks = kPolishKicks,
                      .polish_seed = ctx.planner.polish_seed(r)});
  }
}

/// Polishing shortens some paths more than others, so the balance the
/// search found is off again: a short balancing round follows in which
/// every re-planned path is repaired and polished too, then the latest
/// robots are polished again.
Polished rebalance_polished(SearchContext& ctx, SearchState& s) {
  const SearchMode polishing{.parity = kSingleCells,
                             .polish_kicks = kRebalanceKicks,
                             .cap = ctx.budget.cap_after(ctx.budget.shares().rebalance_moves)};
  balance(ctx, s, polishing);
  return polish_latest(ctx, s);
}

/// The makespan is set by the robot that finishes last; every other
/// robot whose path was not polished takes the path that turns least
/// among those that finish by then. A polished robot keeps its walk:
/// straighten, after this pass, takes out its turns for far less than a
/// second polish would cost.
void turn_less(SearchContext& ctx, SearchState& s, const Polished& polished) {
  const double makespan = s.objective();
  for (int r = 0; r < ctx.robots(); ++r) {
    if (ctx.budget.over()) return;
    if (polished[static_cast<std::size_t>(r)] != 0) continue;
    const PathEffort effort{.variant = kEveryVariant,
                            .walks = walks_worth_it(ctx),
                            .turns_within = makespan,
                            .polish_kicks = kNoPolish,
                            .polish_seed = ctx.planner.polish_seed(r)};
    if (!replan_from_weighed(ctx, s, r, effort)) replan(ctx, s, r, effort);
  }
}

/// Last, every path is rewired where that saves turns at the same length
/// and cells (straighten): the planners weigh turns only among paths they
/// make whole, and a polished walk's order ignores them.
void straighten_paths(SearchContext& ctx, SearchState& s) {
  for (int r = 0; r < ctx.robots(); ++r) {
    if (ctx.budget.time_up()) return;
    CoveragePath& path = s.paths[static_cast<std::size_t>(r)];
    const std::int64_t work = kStraightenWorkPerCell * static_cast<std::int64_t>(path.cells.size());
    const StraightenStats done = straighten(path, work);
    if (done.moves == 0) continue;
    ctx.counts.turns_straightened += done.turns_removed;
    s.cost[static_cast<std::size_t>(r)] = ctx.planner.cost_for(r, path);
  }
}

}  // namespace

void improve_paths(SearchContext& ctx, SearchState& s, const PathEffort& effort) {
  replan_first(ctx, s, effort, false);
}

void finish(SearchContext& ctx, SearchState& s) {
  weigh_paths(ctx, s);
  polish_latest(ctx, s);
  const Polished polished = rebalance_polished(ctx, s);
  turn_less(ctx, s, polished);
  straighten_paths(ctx, s);
}

}  // namespace gridsweep::refine_detail
