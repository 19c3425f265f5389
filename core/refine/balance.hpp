#pragma once

#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// Rounds of balancing, latest robot first, until a round commits nothing
/// or mode.cap is reached: pair moves to each neighbour that finishes
/// sooner, and a chain move for the latest robot when no pair move helps.
/// No move raises the makespan.
void balance(SearchContext& ctx, SearchState& s, const SearchMode& mode);

/// One search: balancing, then kicks each followed by balancing again,
/// until the kicks are spent or mode.cap is reached.
void search(SearchContext& ctx, SearchState& s, const SearchMode& mode);

}  // namespace gridsweep::refine_detail
