#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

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

/// Shortest-path distances between a sub-area's cells, and each cell's
/// nearest cells: what a polish spends most on before it starts, and a
/// function of the cells alone.
struct DistanceTable {
  std::vector<std::int64_t> cells;  ///< row * 2^32 + column of each cell, ascending
  std::vector<std::uint16_t> dist;  ///< cells x cells
  std::vector<int> near;            ///< per cell, its nearest cells (-1 past the last)
};

/// The tables of the sub-areas polished last, for one refinement: the
/// finishing passes polish the same sub-areas again, and the balancing
/// round on polished paths repairs sub-areas that gained or lost a few
/// cells. One asked for again gets its table back; one that gained or
/// lost at most a few cells gets its own from the old one (searches from
/// the new cells, or again from the sources whose paths the lost cells
/// lengthen), exactly the distances a search from every cell gives.
class DistanceCache {
 public:
  explicit DistanceCache(std::size_t max_bytes = std::size_t{32} << 20U) : max_bytes_(max_bytes) {}

  /// The kept table of exactly these cells; null when there is none.
  std::shared_ptr<const DistanceTable> find(const std::vector<std::int64_t>& cells);
  /// The kept table of the most of these cells, none other, lacking at
  /// least one and at most `most_missing`; null when there is none.
  std::shared_ptr<const DistanceTable> subset_of(const std::vector<std::int64_t>& cells,
                                                 std::size_t most_missing) const;
  /// The kept table of the fewest cells that holds all of these and at
  /// most `most_extra` more; null when there is none.
  std::shared_ptr<const DistanceTable> superset_of(const std::vector<std::int64_t>& cells,
                                                   std::size_t most_extra) const;
  /// Keeps a connected area's table (`derived` from a kept one, or
  /// measured from scratch), dropping the least recently used.
  void keep(std::shared_ptr<const DistanceTable> table, bool derived);

  /// How the tables asked for came: found kept, derived from a kept one
  /// (extended or shrunk), measured.
  struct Counts {
    int found = 0;
    int derived = 0;
    int measured = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  static constexpr std::size_t kMostTables = 32;
  std::deque<std::shared_ptr<const DistanceTable>> tables_;  ///< least recently used first
  std::size_t bytes_ = 0;
  std::size_t max_bytes_;
  Counts counts_;
};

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
