#pragma once

#include <vector>

#include "core/plan.hpp"
#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// A search's starting point: its plan, and the block alignment its moves
/// keep whole (kSingleCells for single cells).
struct Start {
  SearchState state;
  int parity = kSingleCells;
};

/// The plan as the refinement gets it, as a search state; a plan without
/// paths (a partition alone) gets them planned whatever the budget, since
/// a plan needs them; they stand for the path stage's, so they spend no
/// iterations.
SearchState state_of(SearchContext& ctx, const Plan& plan);

/// Squares s up: every block of `parity` goes wholly to one robot (the one
/// holding a start in it, else the one holding most of it), cells cut off
/// from their robot's start go to the robot next to them, and every path
/// is planned again, an iteration each.
void square_up(SearchContext& ctx, SearchState& s, int parity);

/// Whether planning spends iterations of the budget.
enum class Spend {
  kIterations,  ///< one a path: the refinement's own work
  kNothing,     ///< the paths a plan needs, in place of the path stage's
};

/// Lists s's cells from s.owner and plans every path afresh with blocks
/// of `parity` (kSingleCells for none), an iteration each unless `spend`
/// says kNothing. Paths planned after the budget's deadline are one cycle
/// merge each, the quickest valid path, so that the plan is ready in time.
void plan_owned(SearchContext& ctx, SearchState& s, int parity, Spend spend = Spend::kIterations);

/// Shares the cells out again at the rate each robot covers its own: a
/// robot whose path takes t for n cells gets a share in proportion to
/// n / t, so that at those rates all would finish together. Sub-areas whose
/// paths revisit much (1-wide aisles, dead ends) shrink at once, where the
/// search would move a few cells a step. A round is kept when it beats the
/// state it started from, and followed by another (at most eight, each an
/// iteration a robot) only when it lowered the objective.
void even_by_time(SearchContext& ctx, SearchState& s);

/// The compact start's owners: a weighted Voronoi split into sub-areas of
/// the right sizes, evened out along chains of sub-areas, since the partition's regions, grown cell by cell,
/// can be ragged enough that no local move straightens them. False, owner untouched, when the deadline passes
/// while the split is being tuned.
bool compact_owners(SearchContext& ctx, std::vector<int>& owner);

}  // namespace gridsweep::refine_detail
