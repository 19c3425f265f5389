#include "core/partition/exploration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gridsweep::detail {

EuclideanDistances::EuclideanDistances(const Grid& grid)
    : cols_(static_cast<std::size_t>(grid.cols())),
      table_(static_cast<std::size_t>(grid.rows()) * static_cast<std::size_t>(grid.cols())) {
  // hypot ignores signs, so |drow|, |dcol| give the very value the reward
  // computed from the signed offsets before.
  bool sqrt_agrees = true;
  for (int drow = 0; drow < grid.rows(); ++drow) {
    for (int dcol = 0; dcol < grid.cols(); ++dcol) {
      const double d = std::hypot(drow, dcol);
      table_[static_cast<std::size_t>(drow) * cols_ + static_cast<std::size_t>(dcol)] = d;
      sqrt_agrees = sqrt_agrees && root_of_squares(drow, dcol) == d;
    }
  }
  // Where this machine's hypot agrees with the square root at every offset
  // of the grid (a correctly rounded hypot does), the root is the table's
  // value at no memory traffic; look-ups in a large map's table miss the
  // cache on almost every other robot.
  if (sqrt_agrees) {
    table_.clear();
    table_.shrink_to_fit();
  }
}

double straightness(Cell candidate, Cell current, Cell previous, bool has_previous) {
  if (!has_previous) return 1.0;
  const double ax = candidate.col - current.col;
  const double ay = candidate.row - current.row;
  const double bx = previous.col - current.col;
  const double by = previous.row - current.row;
  const double norm = std::hypot(ax, ay) * std::hypot(bx, by);
  if (norm == 0.0) return 1.0;
  const double cosine = std::clamp((ax * bx + ay * by) / norm, -1.0, 1.0);
  return std::acos(cosine) / std::numbers::pi;
}

std::size_t best_reward(const RewardInput& in, const std::vector<int>& candidates) {
  const Grid& grid = *in.grid;
  const EuclideanDistances& euclid = *in.distances;
  if (candidates.size() > kMaxCandidates) throw std::invalid_argument("best_reward takes at most 4 candidates");
  // One pass over the other robots for all candidates: each candidate's
  // sum still adds the robots in their order, so it is the same double.
  std::array<Cell, kMaxCandidates> cell{};
  std::array<double, kMaxCandidates> distance{};
  for (std::size_t m = 0; m < candidates.size(); ++m) cell[m] = grid.cell(candidates[m]);
  for (const Cell other : *in.others) {
    for (std::size_t m = 0; m < candidates.size(); ++m) distance[m] += euclid(cell[m], other);
  }
  double largest = 0.0;
  for (std::size_t m = 0; m < candidates.size(); ++m) largest = std::max(largest, distance[m]);
  const Cell current = grid.cell(in.current);
  const Cell previous = in.previous >= 0 ? grid.cell(in.previous) : current;
  std::size_t best = 0;
  double best_value = -1.0;
  for (std::size_t m = 0; m < candidates.size(); ++m) {
    // Normalising by the largest sum keeps RFD in [0, 1] like RFA, so k1 and
    // k2 weigh comparable quantities (DESIGN.md decision 2).
    const double rfd = largest > 0.0 ? distance[m] / largest : 0.0;
    const double rfa = straightness(cell[m], current, previous, in.previous >= 0);
    const double value = in.k1 * rfd + in.k2 * rfa;
    if (value > best_value + 1e-12) {
      best_value = value;
      best = m;
    }
  }
  return best;
}

}  // namespace gridsweep::detail
