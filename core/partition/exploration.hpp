#pragma once

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/grid.hpp"
#include "core/problem.hpp"

namespace gridsweep::detail {

/// std::hypot(drow, dcol) for every offset between two cells of a grid:
/// the reward sums the distance to every other robot at every exploration
/// step, where hypot would be a sizeable share of a large plan's time.
/// Either a table made once (one double per cell of the grid) or, when the
/// square root of the squares gives hypot's very value at every offset of
/// the grid (checked while the table is made), that root, which costs no
/// memory traffic. Both leave the partitions as hypot makes them.
class EuclideanDistances {
 public:
  explicit EuclideanDistances(const Grid& grid);
  double operator()(Cell a, Cell b) const {
    const int drow = std::abs(a.row - b.row);
    const int dcol = std::abs(a.col - b.col);
    if (table_.empty()) return root_of_squares(drow, dcol);
    return table_[static_cast<std::size_t>(drow) * cols_ + static_cast<std::size_t>(dcol)];
  }

 private:
  /// Exact squares (offsets are below 2^26), so one rounding: the root.
  static double root_of_squares(int drow, int dcol) {
    return std::sqrt(static_cast<double>(drow) * drow + static_cast<double>(dcol) * dcol);
  }

  std::size_t cols_;
  std::vector<double> table_;  ///< empty when root_of_squares gives every entry
};

/// The free-state reward of DESIGN.md decision 2 for one robot: RF = k1 *
/// RFD + k2 * RFA over its candidate cells. Ties go to the earlier
/// candidate, so callers control the tie order by the order they list
/// candidates in.
struct RewardInput {
  const Grid* grid = nullptr;
  const EuclideanDistances* distances = nullptr;  ///< for grid
  int current = 0;                                ///< the robot's exploration cell
  int previous = -1;                              ///< the cell before it, -1 on the first step
  const std::vector<Cell>* robots = nullptr;      ///< every robot's exploration cell, in robot order
  int self = -1;                                  ///< the robot choosing: robots[self] is not summed
  double k1 = 0.5;
  double k2 = 0.5;
  /// A lower bound on every candidate's sum of distances to the other
  /// robots, 0 when none is known. With one, a candidate whose RFA alone
  /// outweighs all that the RFDs could change is chosen without the sums.
  double sum_at_least = 0.0;
};

/// What the reward chose, and the largest sum of distances when it summed
/// them (0 when it did not): a caller can bound later sums from it.
struct RewardChoice {
  std::size_t index = 0;  ///< into candidates
  double largest_sum = 0.0;
  std::size_t largest_at = 0;  ///< the candidate with that sum
};

/// Candidates are a cell's free neighbours, so there are at most four.
inline constexpr std::size_t kMaxCandidates = 4;
RewardChoice choose_by_reward(const RewardInput& in, const std::vector<int>& candidates);
/// choose_by_reward's index.
std::size_t best_reward(const RewardInput& in, const std::vector<int>& candidates);

/// The robots' exploration cells, and for each robot a lower bound on the
/// sum of distances from a neighbour of its cell to the others, kept from
/// the last sum the reward made for it: by the triangle inequality each
/// distance has shrunk by no more than the robot's cell has moved since
/// (to the neighbour, at most one more) plus the other robot's has, and
/// together the others moved no more than all robots did.
class ExplorerCells {
 public:
  /// Every robot at its start.
  explicit ExplorerCells(const Problem& problem);

  const std::vector<Cell>& cells() const { return cells_; }
  void move(int robot, Cell to);
  /// For RewardInput::sum_at_least of robot's candidates; 0 when unknown.
  double sum_at_least(int robot) const;
  /// Keeps a sum the reward made for robot: RewardChoice::largest_sum, of
  /// the candidate at `at`. A sum of 0 (none made) keeps the last one.
  void summed(int robot, double sum, Cell at);

 private:
  struct LastSum {
    double sum = 0.0;  ///< 0 before the first
    Cell at;
    double moved_then = 0.0;
  };

  std::vector<Cell> cells_;
  std::vector<LastSum> last_;
  double moved_ = 0.0;  ///< how far all cells moved in all, in straight lines
};

/// RFA: angle(candidate, current, previous) / pi; 1 when there is no previous.
double straightness(Cell candidate, Cell current, Cell previous, bool has_previous);

}  // namespace gridsweep::detail
