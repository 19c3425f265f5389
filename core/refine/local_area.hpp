#pragma once

#include <array>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep::refine_detail {

/// A sub-area copied into its own small grid (its bounding box, plus an
/// optional blocked row and column in front that shifts the parity 2x2
/// blocks align to); every cell outside the sub-area is blocked.
struct LocalArea {
  Grid grid;
  int row0 = 0;
  int col0 = 0;
  std::vector<int> cells;  ///< local indices, ascending
  int start = 0;           ///< local index

  Cell to_global(Cell local) const { return {local.row + row0, local.col + col0}; }
};

LocalArea crop(const Grid& grid, const std::vector<int>& cells, int start, int pad_row, int pad_col);

/// Turns of the step p -> c -> n between adjacent cells of one grid, by
/// index, in DESIGN.md's units: 0 straight on, 1 a quarter turn, 2 back.
inline int turn_at(int p, int c, int n) {
  const int in = c - p;
  const int out = n - c;
  if (in == out) return 0;
  return in == -out ? 2 : 1;
}

/// Turns of a whole walk of local indices (a translation of a path keeps
/// every step, so they are the grid path's turns too).
inline int walk_turns(const std::vector<int>& walk) {
  int count = 0;
  for (std::size_t k = 2; k < walk.size(); ++k) count += turn_at(walk[k - 2], walk[k - 1], walk[k]);
  return count;
}

/// Covering walks (local indices, from area.start) built by merging cycles:
/// the 2x2 blocks aligned to even local rows and columns and a greedy
/// matching of the cells left into dominoes are each a cycle; two cycles
/// with facing parallel edges are joined into one (STC's join, applied to
/// any cycles, ESTC-style), runs along rows first when `rows_first`, so
/// the result turns little. Cycles that cannot be joined are visited by
/// out-and-back steps; the walk's redundant tail is the caller's to cut.
/// Two walks: round the start's cycle one way and the other way.
/// `augment` pairs the cells left single by augmenting paths as well.
std::array<std::vector<int>, 2> cycle_cover_walks(const LocalArea& area, bool rows_first, bool augment);

}  // namespace gridsweep::refine_detail
