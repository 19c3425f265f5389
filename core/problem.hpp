#pragma once

#include <string>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep {

struct Robot {
  std::string id;
  Cell start;
  double speed = 1.0;  ///< cells per unit time
};

/// A grid and the robots that cover it. The constructor refuses what no
/// planner can work with: no robots, empty or duplicate ids, starts outside
/// the grid, on an obstacle or shared, more robots than free cells.
/// Reachability is not required here (see unreachable_cells()).
///
/// The free cells are the passable ones; the cells to cover are a subset of
/// them (all of them unless a mask says otherwise). A cell that needs no
/// cover (a skip zone, a cell a repaired plan has already swept) may be
/// passed through and may stay in nobody's sub-area.
class Problem {
 public:
  Problem(Grid grid, std::vector<Robot> robots);
  /// `no_cover[i]` true: free cell i is passable but needs no cover. An
  /// empty mask means every free cell is to cover; otherwise it has one
  /// entry per cell of the grid.
  Problem(Grid grid, std::vector<Robot> robots, std::vector<bool> no_cover);

  const Grid& grid() const { return grid_; }
  const std::vector<Robot>& robots() const { return robots_; }
  int robot_count() const { return static_cast<int>(robots_.size()); }
  int start_index(int robot) const { return grid_.index(robots_[robot].start); }
  /// The start cells' indices, in robot order.
  std::vector<int> start_indices() const;

  /// Whether cell i is free and needs cover.
  bool to_cover(int i) const {
    return grid_.is_free(i) && (no_cover_.empty() || !no_cover_[static_cast<std::size_t>(i)]);
  }
  /// True when every free cell is to cover (no skipped cells at all).
  bool covers_every_free_cell() const { return no_cover_.empty(); }
  /// Number of cells to cover.
  int cover_count() const { return cover_count_; }
  /// The mask given to the constructor (empty when every free cell is to cover).
  const std::vector<bool>& no_cover() const { return no_cover_; }

  /// Indices of the cells to cover that no robot can reach (4-neighbourhood
  /// through free cells).
  std::vector<int> unreachable_cells() const;
  /// Indices of the free cells that need no cover and that no robot can reach.
  std::vector<int> unreachable_skipped_cells() const;

 private:
  std::vector<int> unreached(bool cover) const;

  Grid grid_;
  std::vector<Robot> robots_;
  std::vector<bool> no_cover_;
  int cover_count_ = 0;
};

}  // namespace gridsweep
