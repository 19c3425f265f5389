#pragma once

#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// The kick: a random small hand-over between two neighbours, committed
/// when neither of them ends up the latest robot. It reshapes boundaries
/// the balancing is stuck on without raising the makespan.
void try_kick(SearchContext& ctx, SearchState& s, const SearchMode& mode);

}  // namespace gridsweep::refine_detail
