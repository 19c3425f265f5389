#pragma once

#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// The chain move, for when every neighbour of a finishes nearly as late
/// as a and no pair move helps: cells move along a chain a -> b1 -> ... -> c
/// of adjacent sub-areas to one that finishes clearly sooner, each robot on
/// it giving about as much as it gets. Committed (true) when every robot on
/// the chain finishes sooner than a did, so the makespan never rises.
bool try_chain_move(SearchContext& ctx, SearchState& s, const SearchMode& mode, int a);

}  // namespace gridsweep::refine_detail
