#pragma once

#include <random>
#include <utility>
#include <vector>

#include "core/problem.hpp"
#include "core/refine/search_state.hpp"

namespace gridsweep::refine_detail {

/// Cells one robot hands to a neighbour, as chosen by CellPicker::pick.
struct PickedCells {
  std::vector<int> cells;
  int stamp = 0;  ///< the picker's mark on those cells, for cells_after
};

/// A and b's cells, both ascending, after a hand-over from a to b.
struct CellsAfter {
  std::vector<int> donor;
  std::vector<int> receiver;
};

/// Which cells a hand-over between two neighbouring robots moves: what
/// every move kind proposes is made of these. Keeps per-cell marks across
/// calls, so that each pick costs the cells it looks at only.
class CellPicker {
 public:
  explicit CellPicker(const Problem& problem)
      : problem_(problem), stamp_(static_cast<std::size_t>(problem.grid().size()), 0) {}

  /// Up to about k cells of a next to b's sub-area (one blob grown from a
  /// random boundary cell, or a band along the whole boundary; whole
  /// blocks of `parity` unless kSingleCells), never a's start, plus
  /// whatever of a that would cut off from its start; none when a has no
  /// cell to give without giving all.
  PickedCells pick(const SearchState& s, int a, int b, int k, bool blob, int parity, std::mt19937_64& rng);

  /// a's and b's cells once `picked` has gone from a to b.
  CellsAfter cells_after(const SearchState& s, int a, int b, const PickedCells& picked) const;

 private:
  int fresh_stamp() { return ++epoch_; }
  bool adjacent(int i, int j) const;
  /// Adds to `moved` the cells of a no longer connected to its start once
  /// `moved` (stamped `taken`) leaves: they border the moved cells, so b
  /// takes them too.
  void add_cut_off(const SearchState& s, int a, int start, int taken, std::vector<int>& moved);

  const Problem& problem_;
  std::vector<int> stamp_;
  int epoch_ = 0;
};

}  // namespace gridsweep::refine_detail
