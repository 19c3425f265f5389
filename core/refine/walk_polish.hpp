#pragma once

#include <cstdint>
#include <vector>

#include "core/refine/distance_table.hpp"
#include "core/refine/local_area.hpp"

namespace gridsweep::refine_detail {

/// How much polish_walk searches.
struct PolishEffort {
  int kicks = 0;           ///< perturbations after the first local optimum
  std::uint64_t seed = 1;  ///< for the perturbations; same seed, same walk
  /// Stop as soon as the walk is this short (0: as short as it gets): a
  /// walk changed no more than needed keeps more of its straight runs.
  int target_length = 0;
};

/// Sub-areas larger than this are returned unpolished: the distance table
/// polish_walk keeps grows with the square of the cells.
constexpr int kMaxPolishCells = 1500;

/// Shortens a covering walk (local indices of `area`, from area.start).
/// A covering walk is fixed by the order in which it first visits the
/// cells, joined by shortest paths, so its length is that of an open
/// travelling-salesman tour over the area's shortest-path distances; the
/// order is improved by 2-opt and Or-opt moves around its long links, then
/// by `effort.kicks` rounds of a local double bridge followed by the same
/// descent (iterated local search). The start stays first. The result is
/// never longer than `walk`. `tables`, when given, supplies and keeps the
/// distance table.
std::vector<int> polish_walk(const LocalArea& area, const std::vector<int>& walk, const PolishEffort& effort,
                             DistanceCache* tables = nullptr);

/// A covering walk rebuilt from a sub-area's path before cells moved in or
/// out of it: `cells_in_order` (local indices; cells no longer in the area
/// are skipped) gives the order of first visits, the start first, the
/// area's cells it misses are inserted where they lengthen the walk least,
/// and the walk is then polished as polish_walk does. Much cheaper than
/// planning and polishing from scratch, as the order is nearly polished
/// already. Empty when the area has more than kMaxPolishCells cells or is
/// not connected.
std::vector<int> repair_walk(const LocalArea& area, const std::vector<int>& cells_in_order,
                             const PolishEffort& effort, DistanceCache* tables = nullptr);

}  // namespace gridsweep::refine_detail
