#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "core/refine/local_area.hpp"

namespace gridsweep::refine_detail {

/// Cities each city keeps as move partners: the nearest by walking
/// distance. Gains only come from replacing a link longer than one step,
/// and the cities such a link can be swapped towards are close by.
constexpr int kNearCities = 10;
/// A distance between cities that cannot reach each other.
constexpr std::uint16_t kUnreachable = std::numeric_limits<std::uint16_t>::max();

/// Shortest-path distances between a sub-area's cells, and each cell's
/// nearest cells: what a polish spends most on before it starts, and a
/// function of the cells alone.
struct DistanceTable {
  std::vector<std::int64_t> cells;  ///< row * 2^32 + column of each cell, ascending
  std::vector<std::uint16_t> dist;  ///< cells x cells
  std::vector<int> near;            ///< per cell, its nearest cells (-1 past the last)

  /// Whether every cell reaches every other: the first row says.
  bool connected() const {
    const auto first_row = dist.begin() + static_cast<std::ptrdiff_t>(cells.size());
    return std::find(dist.begin(), first_row, kUnreachable) == first_row;
  }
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

/// The table of `area`, whose cities are its cells in order (`city_of`:
/// local index -> city, -1 outside): kept in `tables` already, or extended
/// from a kept one of a few cells fewer, or shrunk from one of a few cells
/// more, or measured by breadth-first searches, 64 at a time (one bit of a
/// word each). A new table is kept when the area is connected; `tables`
/// may be null.
std::shared_ptr<const DistanceTable> distance_table(const LocalArea& area, const std::vector<int>& city_of,
                                                    DistanceCache* tables);

}  // namespace gridsweep::refine_detail
