#pragma once

#include <optional>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/refine/search_context.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// A hand-over of cells from a donor to a neighbouring receiver, the unit
/// every move kind is made of. It goes through three steps: propose picks
/// the cells, price plans the two paths, commit puts it into the plan.
struct Move {
  int donor = kNoRobot;
  int receiver = kNoRobot;
  std::vector<int> moved;  ///< cells that change owner, donor -> receiver
  std::vector<int> donor_cells;
  std::vector<int> receiver_cells;
  CoveragePath donor_path;
  CoveragePath receiver_path;
  PathCost donor_cost;
  PathCost receiver_cost;

  /// The later of the two robots' times after the move (once priced).
  double later_time() const;
};

/// Up to about k of a's cells handed to b (CellPicker::pick); none when a
/// has no cell to give. The move's cells only: price() plans its paths.
std::optional<Move> propose(SearchContext& ctx, const SearchState& s, const SearchMode& mode, int a, int b,
                            int k, bool blob);

/// A floor on robot r's time over `cells`, known without planning: a
/// covering path is as long as its cells at least, and turns only add to
/// its time (turn_cost >= 0). A move that would pass on a large cut-off
/// part of the donor fails on it unplanned.
double at_least_time(const SearchContext& ctx, int r, const std::vector<int>& cells);

/// Plans the move's two paths, the receiver's first: false, with the
/// donor's left unplanned, when the receiver alone finishes later than
/// `limit`, as no caller keeps such a move (most rejected moves give too
/// much, and each path planned is a cycle merge or a polish).
bool price(SearchContext& ctx, const SearchState& s, const SearchMode& mode, Move& move, double limit);

/// Cells worth moving from a to b: the share that would even out their
/// times if each cell costs what it costs now on average.
int transfer_estimate(const SearchState& s, int a, int b);

/// Puts a priced move into the plan.
void commit(SearchContext& ctx, SearchState& s, Move move);

}  // namespace gridsweep::refine_detail
