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

namespace {

/// How far apart two values must be for their order to be sure when one is
/// only known to within a bound: far above the rounding of a sum of a few
/// thousand distances and the comparison's own 1e-12.
constexpr double kSureGap = 1e-6;

/// The candidate the reward picks when RFA alone decides it: when every
/// RFD lies within `rfd_spread` of every other, a unique best RFA whose
/// lead over the rest exceeds all that k1 * RFD could take back wins
/// whatever the RFDs are, since it beats each other value by more than
/// the comparison's 1e-12. -1 when RFA does not decide.
int decided_by_straightness(const RewardInput& in, const std::array<double, kMaxCandidates>& rfa,
                            std::size_t count, double rfd_spread) {
  if (in.k1 < 0.0 || in.k2 < 0.0) return -1;
  std::size_t best = 0;
  for (std::size_t m = 1; m < count; ++m) {
    if (rfa[m] > rfa[best]) best = m;
  }
  for (std::size_t m = 0; m < count; ++m) {
    if (m != best && in.k2 * (rfa[best] - rfa[m]) <= in.k1 * rfd_spread + kSureGap) return -1;
  }
  return static_cast<int>(best);
}

}  // namespace

RewardChoice choose_by_reward(const RewardInput& in, const std::vector<int>& candidates) {
  const Grid& grid = *in.grid;
  const EuclideanDistances& euclid = *in.distances;
  const std::size_t count = candidates.size();
  if (count > kMaxCandidates) throw std::invalid_argument("best_reward takes at most 4 candidates");
  std::array<Cell, kMaxCandidates> cell{};
  for (std::size_t m = 0; m < count; ++m) cell[m] = grid.cell(candidates[m]);
  const Cell current = grid.cell(in.current);
  const Cell previous = in.previous >= 0 ? grid.cell(in.previous) : current;
  std::array<double, kMaxCandidates> rfa{};
  for (std::size_t m = 0; m < count; ++m) rfa[m] = straightness(cell[m], current, previous, in.previous >= 0);

  const auto others = static_cast<double>(in.robots->size()) - (in.self >= 0 ? 1.0 : 0.0);
  if (in.sum_at_least > 0.0 && others > 0.0) {
    // Two candidates' sums differ by at most `others` times their distance
    // (the triangle inequality, robot by robot), and the largest sum is at
    // least sum_at_least, so RFDs (sum / largest sum) lie within this of
    // each other.
    double apart = 0.0;
    for (std::size_t a = 0; a < count; ++a) {
      for (std::size_t b = a + 1; b < count; ++b) apart = std::max(apart, euclid(cell[a], cell[b]));
    }
    const int decided = decided_by_straightness(in, rfa, count, others * apart / in.sum_at_least);
    if (decided >= 0) return RewardChoice{static_cast<std::size_t>(decided), 0.0, 0};
  }

  // One pass over the other robots for all candidates: each candidate's
  // sum still adds the robots in their order, so it is the same double.
  std::array<double, kMaxCandidates> distance{};
  const std::vector<Cell>& robots = *in.robots;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (static_cast<int>(j) == in.self) continue;
    for (std::size_t m = 0; m < count; ++m) distance[m] += euclid(cell[m], robots[j]);
  }
  RewardChoice choice;
  for (std::size_t m = 0; m < count; ++m) {
    if (distance[m] > choice.largest_sum) {
      choice.largest_sum = distance[m];
      choice.largest_at = m;
    }
  }
  const double largest = choice.largest_sum;
  double best_value = -1.0;
  for (std::size_t m = 0; m < count; ++m) {
    // Normalising by the largest sum keeps RFD in [0, 1] like RFA, so k1 and
    // k2 weigh comparable quantities (DESIGN.md decision 2).
    const double rfd = largest > 0.0 ? distance[m] / largest : 0.0;
    const double value = in.k1 * rfd + in.k2 * rfa[m];
    if (value > best_value + 1e-12) {
      best_value = value;
      choice.index = m;
    }
  }
  return choice;
}

std::size_t best_reward(const RewardInput& in, const std::vector<int>& candidates) {
  return choose_by_reward(in, candidates).index;
}

ExplorerCells::ExplorerCells(const Problem& problem)
    : last_(static_cast<std::size_t>(problem.robot_count())) {
  for (int r = 0; r < problem.robot_count(); ++r)
    cells_.push_back(problem.grid().cell(problem.start_index(r)));
}

void ExplorerCells::move(int robot, Cell to) {
  Cell& at = cells_[static_cast<std::size_t>(robot)];
  moved_ += std::hypot(to.row - at.row, to.col - at.col);
  at = to;
}

double ExplorerCells::sum_at_least(int robot) const {
  const LastSum& last = last_[static_cast<std::size_t>(robot)];
  if (last.sum <= 0.0) return 0.0;
  const Cell at = cells_[static_cast<std::size_t>(robot)];
  const auto others = static_cast<double>(cells_.size() - 1);
  const double away = std::hypot(at.row - last.at.row, at.col - last.at.col) + 1.0;
  // The small factors and the 1 keep the bound below the sum the reward
  // would make, whatever the rounding of this sum, of moved_ and of that sum.
  const double bound =
      last.sum * (1.0 - 1e-9) - (others * away + (moved_ - last.moved_then)) * (1.0 + 1e-9) - 1.0;
  return std::max(0.0, bound);
}

void ExplorerCells::summed(int robot, double sum, Cell at) {
  if (sum > 0.0) last_[static_cast<std::size_t>(robot)] = {sum, at, moved_};
}

}  // namespace gridsweep::detail
