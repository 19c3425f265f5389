#pragma once

#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// The pair move: cells from a to its neighbour b, which finishes sooner,
/// about as many as would even out their times, halved on every rejection.
/// Committed (true) when the later of the two finishes sooner than before,
/// or as soon with less work in all, so the makespan never rises.
bool try_pair_move(SearchContext& ctx, SearchState& s, const SearchMode& mode, int a, int b);

}  // namespace gridsweep::refine_detail
