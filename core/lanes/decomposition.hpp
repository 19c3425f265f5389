#pragma once

#include <vector>

#include "core/grid.hpp"

namespace gridsweep::lanes {

/// The way a lane runs: along a row (its cells share a row) or along a column.
enum class Axis { kRows, kColumns };

/// A straight run of cells: `length` cells from `first` along `axis`.
struct Lane {
  Cell first;
  int length = 0;
  Axis axis = Axis::kRows;

  Cell last() const {
    return axis == Axis::kRows ? Cell{first.row, first.col + length - 1}
                               : Cell{first.row + length - 1, first.col};
  }
  /// The lane's index across the lanes of its axis: its row or its column.
  int across() const { return axis == Axis::kRows ? first.row : first.col; }
  /// Where along the lane a cell of it lies, 0 at `first`.
  int along(Cell c) const { return axis == Axis::kRows ? c.col - first.col : c.row - first.row; }
  Cell at(int k) const {
    return axis == Axis::kRows ? Cell{first.row, first.col + k} : Cell{first.row + k, first.col};
  }
};

/// One region of a boustrophedon decomposition: a stack of runs, each
/// overlapping the next and no other, swept in lanes along `axis` (the way
/// that gives fewer lanes, so fewer turns).
struct Region {
  Axis axis = Axis::kRows;
  std::vector<int> cells;  ///< grid indices, in index order
};

struct Decomposition {
  std::vector<int> region_of;  ///< per grid cell: its region, -1 outside the cells given
  std::vector<Region> regions;
};

/// The boustrophedon decomposition of the cells marked in `cells` (one
/// entry per grid cell): their maximal runs along `runs` (rows or
/// columns), a run and the next across joined into one region when each
/// overlaps the other and nothing else there, so a region ends wherever
/// the run structure changes (a run splits, two merge, one begins or
/// ends). Each region is then swept along whichever axis cuts it into
/// fewer maximal runs, `runs` on a tie.
Decomposition decompose(const Grid& grid, const std::vector<bool>& cells, Axis runs);

/// The maximal runs along `axis` of the cells of `cells` (grid indices,
/// any order): sorted by across(), then by where they begin.
std::vector<Lane> runs_of(const Grid& grid, const std::vector<int>& cells, Axis axis);

}  // namespace gridsweep::lanes
