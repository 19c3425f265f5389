#pragma once

#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/grid.hpp"
#include "core/plan.hpp"
#include "core/refine/area_path.hpp"

namespace gridsweep::refine_detail {

/// Times closer than this are equal: costs are sums of doubles.
inline constexpr double kEps = 1e-9;

/// A whole candidate plan of the search: owners, each robot's cells
/// (ascending), paths and their costs.
struct SearchState {
  std::vector<int> owner;
  std::vector<std::vector<int>> cells;
  std::vector<CoveragePath> paths;
  std::vector<PathCost> cost;
  std::vector<PathVariant> variant;  ///< per robot, the way its path is planned during the search

  /// The time to finish: the latest robot's time.
  double objective() const;
  /// Every robot's time, summed: the work in all.
  double total() const;
  /// Finishes sooner, then less work in all.
  bool beats(const SearchState& other) const;

  double time_of(int r) const { return cost[static_cast<std::size_t>(r)].time; }
  const std::vector<int>& cells_of(int r) const { return cells[static_cast<std::size_t>(r)]; }
};

/// Each robot's cells listed again from `owner`, ascending.
void list_cells(SearchState& s, int grid_cells);

/// Robots whose sub-areas touch r's, soonest to finish first.
std::vector<int> neighbours(const Grid& grid, const SearchState& s, int r);

}  // namespace gridsweep::refine_detail
