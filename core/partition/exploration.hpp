#pragma once

#include <cstdlib>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep::detail {

/// std::hypot(drow, dcol) for every offset between two cells of a grid,
/// computed once: the reward sums the distance to every other robot at
/// every exploration step, where hypot would be a sizeable share of a
/// large plan's time, and a look-up of the same value leaves the
/// partitions as hypot makes them. Costs one double per cell of the grid.
class EuclideanDistances {
 public:
  explicit EuclideanDistances(const Grid& grid);
  double operator()(Cell a, Cell b) const {
    return table_[static_cast<std::size_t>(std::abs(a.row - b.row)) * cols_ +
                  static_cast<std::size_t>(std::abs(a.col - b.col))];
  }

 private:
  std::size_t cols_;
  std::vector<double> table_;
};

/// The free-state reward of DESIGN.md decision 2 for one robot: RF = k1 *
/// RFD + k2 * RFA over its candidate cells. Returns the index into
/// candidates of the best one; ties go to the earlier candidate, so callers
/// control the tie order by the order they list candidates in.
struct RewardInput {
  const Grid* grid = nullptr;
  const EuclideanDistances* distances = nullptr;  ///< for grid
  int current = 0;                                ///< the robot's exploration cell
  int previous = -1;                              ///< the cell before it, -1 on the first step
  const std::vector<Cell>* others = nullptr;      ///< other robots' exploration cells
  double k1 = 0.5;
  double k2 = 0.5;
};
/// Candidates are a cell's free neighbours, so there are at most four.
inline constexpr std::size_t kMaxCandidates = 4;
std::size_t best_reward(const RewardInput& in, const std::vector<int>& candidates);

/// RFA: angle(candidate, current, previous) / pi; 1 when there is no previous.
double straightness(Cell candidate, Cell current, Cell previous, bool has_previous);

}  // namespace gridsweep::detail
