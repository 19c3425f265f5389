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

/// The plan as the refinement gets it, as a search state.
SearchState state_of(const SearchContext& ctx, const Plan& plan);

/// Squares s up: every block of `parity` goes wholly to one robot (the one
/// holding a start in it, else the one holding most of it), cells cut off
/// from their robot's start go to the robot next to them, and every path
/// is planned again, an iteration each.
void square_up(SearchContext& ctx, SearchState& s, int parity);

/// The compact start's owners: a weighted Voronoi split into sub-areas of
/// the right sizes, since the partition's regions, grown cell by cell, can
/// be ragged enough that no local move straightens them. False, owner
/// untouched, when the deadline passes while the split is being tuned.
bool compact_owners(SearchContext& ctx, std::vector<int>& owner);

}  // namespace gridsweep::refine_detail
