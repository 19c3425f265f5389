#pragma once

#include "core/refine/area_path.hpp"
#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// Each sub-area as it is, with the best path found at `effort`, an
/// iteration a robot.
void improve_paths(SearchContext& ctx, SearchState& s, const PathEffort& effort);

/// The finishing passes after the search, in order: every path re-planned
/// with every candidate (kept for the passes after), the latest robots'
/// paths polished, a balancing round on polished paths, the others' paths
/// turning less where that costs no time, and last every path rewired
/// where that saves turns at the same length.
void finish(SearchContext& ctx, SearchState& s);

}  // namespace gridsweep::refine_detail
