#include "core/refine/refine.hpp"

#include <algorithm>
#include <array>

#include "core/refine/balance.hpp"
#include "core/refine/blocks.hpp"
#include "core/refine/finish.hpp"
#include "core/refine/search_context.hpp"
#include "core/refine/starts.hpp"

namespace gridsweep {

namespace {

using refine_detail::kEps;
using refine_detail::kEveryVariant;
using refine_detail::kNoPolish;
using refine_detail::kSingleCells;
using refine_detail::SearchContext;
using refine_detail::SearchMode;
using refine_detail::Start;

/// A search phase of the pipeline: moves of `parity`, paths by their won
/// variant, until the iterations reach `cap`.
SearchMode searching(int parity, int cap) {
  return SearchMode{.parity = parity, .polish_kicks = kNoPolish, .cap = cap};
}

/// The searches of the starts, then of the best start: its state, once
/// searched, is the one the finishing passes take.
Start& search_starts(SearchContext& ctx, std::array<Start, 4>& starts, GivenPartition partition) {
  const refine_detail::BudgetShares& shares = ctx.budget.shares();
  Start& given = starts[0];
  Start& squared = starts[1];
  Start& compact_squared = starts[2];
  Start& compact = starts[3];
  // On small maps the budget is ample and the plan as given is searched
  // too: whole blocks fit a few dozen cells badly.
  if (shares.ample) {
    refine_detail::improve_paths(ctx, given.state,
                                 refine_detail::PathEffort{.variant = kEveryVariant, .walks = true});
    search(ctx, given.state, searching(given.parity, ctx.budget.cap_after(shares.per_start)));
  }
  // Squaring up re-plans every path, an iteration each. On a budget too
  // small for two descents to get far (large maps), the compact start
  // alone: the squared one starts faster but ends worse.
  if (shares.roomy && ctx.budget.affords(ctx.robots())) {
    refine_detail::square_up(ctx, squared.state, squared.parity);
    search(ctx, squared.state, searching(squared.parity, ctx.budget.cap_after(shares.per_start)));
  }
  // A compact split handed over comes with its paths planned (state_of).
  const bool compact_given = partition == GivenPartition::kCompact;
  const bool compact_made = !compact_given && ctx.budget.affords(ctx.robots()) &&
                            refine_detail::compact_owners(ctx, compact.state.owner);
  if (compact_given || compact_made) {
    // Squaring the compact split up re-attaches the cells it cuts off,
    // which on maps of narrow passages hands whole rooms over; a search on
    // whole blocks wins that back only on a roomy budget, so the split is
    // searched as it is too, shared out again by the robots' rates first.
    if (shares.roomy && ctx.budget.affords(2 * ctx.robots())) {
      compact_squared.state.owner = compact.state.owner;
      refine_detail::square_up(ctx, compact_squared.state, compact_squared.parity);
      search(ctx, compact_squared.state,
             searching(compact_squared.parity, ctx.budget.cap_after(shares.per_start)));
    }
    if (compact_made) refine_detail::plan_owned(ctx, compact.state, compact.parity);
    refine_detail::even_by_time(ctx, compact.state);
    const int cap = shares.roomy ? ctx.budget.cap_after(shares.per_start) : shares.searches;
    search(ctx, compact.state, searching(compact.parity, cap));
  }
  Start* best = &starts[0];
  for (Start& start : starts) {
    if (start.state.beats(best->state)) best = &start;
  }
  // Whole blocks cannot split an odd share of blocks evenly (8 robots on
  // 340 blocks: 43 or 42 each); a last round of single-cell moves can.
  const bool blocks = best->parity != kSingleCells;
  const int cell_round = blocks ? shares.cell_round : 0;
  search(ctx, best->state,
         searching(best->parity, std::max(ctx.budget.iterations(), shares.searches - cell_round)));
  if (blocks) search(ctx, best->state, searching(kSingleCells, shares.searches));
  return *best;
}

/// What ended the refinement: time when it stopped a phase, the iteration
/// budget when the search used its whole share or the finishing passes
/// ran out, else the search converged.
RefineStop stop_of(const refine_detail::Budget& budget, bool search_cut) {
  if (budget.stopped_by_time()) return budget.time_stop();
  if (search_cut || budget.iterations() >= budget.shares().total) return RefineStop::kIterationBudget;
  return RefineStop::kConverged;
}

}  // namespace

// Up to four starts are searched, each with a share of the budget, then
// the best of them with the rest: compact sub-areas of the right sizes as
// they are; on roomy budgets, the partition squared up to whole 2x2 blocks
// of the alignment the obstacles leave most blocks whole in, where cycle
// merging is exact, and the compact sub-areas squared up the same way; and,
// on small maps only, the plan as given. The finishing
// passes keep a share of their own (BudgetShares), so a search that uses
// all it may use is still followed by them.
bool refine_searches_partition(const Problem& problem, const PlanOptions& options) {
  const refine_detail::Budget budget(problem, options, Deadline{});
  return budget.shares().roomy || budget.shares().ample;
}

Plan refine(const Problem& problem, const Plan& plan, const PlanOptions& options, const Deadline& deadline,
            RefineStats* stats, GivenPartition given) {
  SearchContext ctx{.problem = problem,
                    .budget = refine_detail::Budget(problem, options, deadline),
                    .planner = refine_detail::AreaPlanner(problem, options),
                    .picker = refine_detail::CellPicker(problem),
                    .rng = std::mt19937_64(options.seed),
                    .counts = {},
                    .failed_chain = {}};
  const refine_detail::SearchState initial = refine_detail::state_of(ctx, plan);
  RefineStats done;
  done.start_objective = initial.objective();
  done.end_objective = done.start_objective;
  Plan out = plan;
  out.paths = initial.paths;
  bool search_cut = false;  ///< whether the best start's search used its whole share
  if (!ctx.budget.over()) {
    const int parity = refine_detail::best_block_parity(problem.grid());
    std::array<Start, 4> starts{
        Start{.state = initial, .parity = kSingleCells}, Start{.state = initial, .parity = parity},
        Start{.state = initial, .parity = parity}, Start{.state = initial, .parity = kSingleCells}};
    refine_detail::SearchState& best = search_starts(ctx, starts, given).state;
    search_cut = ctx.budget.iterations() >= ctx.budget.shares().searches;
    refine_detail::finish(ctx, best);
    // The objective cannot rise (no pass keeps a worse path); the check
    // keeps the promise should a pass ever break that.
    if (best.objective() <= done.start_objective + kEps) {
      done.end_objective = best.objective();
      out.partition.owner = best.owner;
      out.paths = best.paths;
    }
  }
  done.iterations = ctx.budget.iterations();
  done.accepted = ctx.counts.accepted;
  done.stopped_by = stop_of(ctx.budget, search_cut);
  done.turns_straightened = ctx.counts.turns_straightened;
  if (stats != nullptr) *stats = done;
  return out;
}

}  // namespace gridsweep
