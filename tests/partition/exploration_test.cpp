// The free-state reward's shortcuts: the distance table or root, and the
// bound that lets a choice skip the sums, each against the plain sums.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/partition/exploration.hpp"
#include "tests/support/generated_maps.hpp"

namespace gridsweep {
namespace {

using detail::choose_by_reward;
using detail::EuclideanDistances;
using detail::ExplorerCells;
using detail::RewardInput;
using testing_support::generated_problem;

TEST(EuclideanDistances, GiveHypotAtEveryOffset) {
  for (const auto& [rows, cols] : {std::pair{1, 1}, std::pair{7, 300}, std::pair{129, 65}}) {
    const Grid grid(rows, cols, std::vector<bool>(static_cast<std::size_t>(rows * cols), false));
    const EuclideanDistances euclid(grid);
    for (int drow = 0; drow < rows; ++drow) {
      for (int dcol = 0; dcol < cols; ++dcol) {
        ASSERT_EQ(euclid({drow, 0}, {0, dcol}), std::hypot(drow, dcol)) << drow << ", " << dcol;
        ASSERT_EQ(euclid({0, dcol}, {drow, 0}), std::hypot(drow, dcol)) << drow << ", " << dcol;
      }
    }
  }
}

/// The reward's sums made the plain way, for the bound to be checked with.
double sum_to_others(const std::vector<Cell>& cells, int self, Cell from) {
  double sum = 0.0;
  for (std::size_t j = 0; j < cells.size(); ++j) {
    if (static_cast<int>(j) != self) sum += std::hypot(from.row - cells[j].row, from.col - cells[j].col);
  }
  return sum;
}

/// Robots walk at random (steps and jumps) on generated maps; at each
/// step, one robot's choice among its cell's free neighbours, made with
/// the bound kept by ExplorerCells, must be the choice made without one,
/// and the bound must lie below every neighbour's sum.
TEST(RewardBound, ChoosesAsTheSumsDoAndStaysBelowThem) {
  int decided_by_bound = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Problem problem = generated_problem({40, 60, 0.15, 3 + static_cast<int>(seed) * 4, seed});
    const Grid& grid = problem.grid();
    const EuclideanDistances euclid(grid);
    ExplorerCells explorers(problem);
    std::vector<int> at = problem.start_indices();
    std::vector<int> previous(at.size(), -1);
    std::mt19937_64 random(seed);
    for (int step = 0; step < 3000; ++step) {
      const int r = static_cast<int>(random() % at.size());
      std::array<int, 4> next{};
      const int n = grid.free_neighbours(at[static_cast<std::size_t>(r)], next);
      if (n == 0) continue;
      const std::vector<int> candidates(next.begin(), next.begin() + n);
      RewardInput in{&grid,
                     &euclid,
                     at[static_cast<std::size_t>(r)],
                     previous[static_cast<std::size_t>(r)],
                     &explorers.cells(),
                     r,
                     0.5,
                     0.5,
                     0.0};
      const detail::RewardChoice plain = choose_by_reward(in, candidates);
      in.sum_at_least = explorers.sum_at_least(r);
      for (int c : candidates) {
        ASSERT_LE(in.sum_at_least, sum_to_others(explorers.cells(), r, grid.cell(c)));
      }
      const detail::RewardChoice bounded = choose_by_reward(in, candidates);
      ASSERT_EQ(bounded.index, plain.index) << "seed " << seed << " step " << step;
      decided_by_bound += bounded.largest_sum == 0.0 ? 1 : 0;
      explorers.summed(r, bounded.largest_sum, grid.cell(candidates[bounded.largest_at]));
      // Mostly a step to the chosen cell; now and then a jump anywhere.
      const int to = random() % 8 == 0 ? static_cast<int>(random() % static_cast<std::uint64_t>(grid.size()))
                                       : candidates[plain.index];
      if (!grid.is_free(to)) continue;
      previous[static_cast<std::size_t>(r)] = at[static_cast<std::size_t>(r)];
      at[static_cast<std::size_t>(r)] = to;
      explorers.move(r, grid.cell(to));
    }
  }
  // The bound is worth having only when it decides.
  EXPECT_GT(decided_by_bound, 0);
}

TEST(RewardBound, WithoutOtherRobotsTheSumsAreZeroAndStraightnessDecides) {
  const Problem problem = generated_problem({10, 10, 0.0, 1, 3});
  const Grid& grid = problem.grid();
  const EuclideanDistances euclid(grid);
  const ExplorerCells explorers(problem);
  const int at = problem.start_index(0);
  std::array<int, 4> next{};
  const int n = grid.free_neighbours(at, next);
  const std::vector<int> candidates(next.begin(), next.begin() + n);
  const RewardInput in{&grid, &euclid, at, -1, &explorers.cells(), 0, 0.5, 0.5, 0.0};
  const detail::RewardChoice choice = choose_by_reward(in, candidates);
  EXPECT_EQ(choice.index, 0U);  // every candidate is as straight with no previous cell: the first wins
  EXPECT_EQ(choice.largest_sum, 0.0);
  EXPECT_EQ(explorers.sum_at_least(0), 0.0);
}

}  // namespace
}  // namespace gridsweep
