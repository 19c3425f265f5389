#include "core/partition/balanced_voronoi.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/partition/even_out.hpp"

namespace gridsweep {

namespace {

constexpr int kRounds = 200;
/// Cells the rounds may settle in all, so that on the largest maps the
/// weights' tuning (one pass over the map a round) leaves time for the
/// chains that even sizes out, which do the rest; never fewer rounds than
/// kFewestRounds.
constexpr double kRoundCells = 2.0e8;
constexpr int kFewestRounds = 20;
/// The first step, as a share of the distance across a sub-area of the
/// mean size, and the smallest, below which the weights have settled.
constexpr double kFirstStep = 0.1;
constexpr double kSmallestStep = 1.0 / 64.0;
constexpr int kStaleRounds = 8;

class BalancedVoronoi {
 public:
  BalancedVoronoi(const Problem& problem, const Deadline& deadline)
      : problem_(problem), grid_(problem.grid()), robots_(problem.robot_count()), deadline_(deadline) {
    weight_.assign(static_cast<std::size_t>(robots_), 0.0);
    key_.assign(static_cast<std::size_t>(grid_.size()), 0.0);
    queue_.reserve(static_cast<std::size_t>(grid_.free_count()));
    assign();
    target_ = fair_shares(problem, Partition{owner_});
  }

  Partition run() {
    deadline_.check();
    // All weights are still 0: the plain split is the first candidate.
    Partition best{owner_};
    double best_error = imbalance(sizes_);
    // Sizes jump when a weight lets a sub-area spill through a doorway into
    // a room, so a weight moves by a step of fixed size, up when too large
    // and down when too small; the step halves when a few rounds bring no
    // better split.
    double mean_target = 0.0;
    for (double t : target_) mean_target += t / robots_;
    double step = kFirstStep * std::sqrt(std::max(mean_target, 1.0));
    int stale = 0;
    // Every round's split is valid, so the deadline ends the tuning with
    // the best one so far rather than with no split.
    const int rounds =
        std::clamp(static_cast<int>(kRoundCells / std::max(1, grid_.free_count())), kFewestRounds, kRounds);
    for (int round = 0; round < rounds && best_error > 0.0 && step > kSmallestStep; ++round) {
      if (deadline_.passed()) break;
      for (int r = 0; r < robots_; ++r) {
        const double excess = sizes_[static_cast<std::size_t>(r)] - target_[static_cast<std::size_t>(r)];
        if (std::abs(excess) > 1.0) weight_[static_cast<std::size_t>(r)] += excess > 0.0 ? step : -step;
      }
      assign();
      const double error = imbalance(sizes_);
      if (error < best_error) {
        best.owner = owner_;
        best_error = error;
        stale = 0;
      } else if (++stale >= kStaleRounds) {
        step /= 2.0;
        stale = 0;
      }
    }
    even_out(problem_, best, target_, deadline_);
    return best;
  }

 private:
  /// A breadth-first search from every start at once, each start entering
  /// it at its weight: cells are settled in order of weight + distance, so
  /// a cell goes to the robot with the least of it, and joins the sub-area
  /// of the cell that reached it, which keeps every sub-area one tree
  /// rooted at its start. Starts are their robots' from the outset. One
  /// pass over the map, whatever the number of robots, into owner_ and
  /// sizes_, which every round reuses (200 rounds of a fresh partition and
  /// a count over it cost a fifth of the time on 512x512).
  void assign() {
    owner_.assign(static_cast<std::size_t>(grid_.size()), kNoOwner);
    sizes_.assign(static_cast<std::size_t>(robots_), 0);
    std::vector<int> sources(static_cast<std::size_t>(robots_));
    std::iota(sources.begin(), sources.end(), 0);
    std::stable_sort(sources.begin(), sources.end(), [&](int a, int b) {
      return weight_[static_cast<std::size_t>(a)] < weight_[static_cast<std::size_t>(b)];
    });
    for (int r = 0; r < robots_; ++r) {
      owner_[static_cast<std::size_t>(problem_.start_index(r))] = r;
      ++sizes_[static_cast<std::size_t>(r)];
    }
    queue_.clear();
    std::size_t head = 0;
    std::size_t next_source = 0;
    std::array<int, 4> next{};
    // Two sorted streams merged: the starts by weight, and the queue, whose
    // keys never decrease since each push is a popped key plus one.
    while (head < queue_.size() || next_source < sources.size()) {
      int cell = 0;
      double key = 0.0;
      const bool take_source =
          next_source < sources.size() &&
          (head == queue_.size() || weight_[static_cast<std::size_t>(sources[next_source])] <=
                                        key_[static_cast<std::size_t>(queue_[head])]);
      if (take_source) {
        const int r = sources[next_source++];
        cell = problem_.start_index(r);
        key = weight_[static_cast<std::size_t>(r)];
      } else {
        cell = queue_[head++];
        key = key_[static_cast<std::size_t>(cell)];
      }
      const int owner = owner_[static_cast<std::size_t>(cell)];
      const int n = grid_.free_neighbours(cell, next);
      for (int k = 0; k < n; ++k) {
        const auto j = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
        if (owner_[j] != kNoOwner) continue;
        owner_[j] = owner;
        ++sizes_[static_cast<std::size_t>(owner)];
        key_[j] = key + 1.0;
        queue_.push_back(static_cast<int>(j));
      }
    }
  }

  /// The largest miss of a sub-area's target, too large or too small, in
  /// cells (one cell is rounding).
  double imbalance(const std::vector<int>& sizes) const {
    double worst = 0.0;
    for (int r = 0; r < robots_; ++r)
      worst = std::max(worst,
                       std::abs(sizes[static_cast<std::size_t>(r)] - target_[static_cast<std::size_t>(r)]));
    return std::max(0.0, worst - 1.0);
  }

  const Problem& problem_;
  const Grid& grid_;
  int robots_;
  const Deadline& deadline_;
  std::vector<double> weight_;
  std::vector<double> target_;
  std::vector<double> key_;
  std::vector<int> queue_;
  std::vector<int> owner_;  ///< the latest split
  std::vector<int> sizes_;  ///< its sub-areas' cells
};

}  // namespace

Partition partition_balanced_voronoi(const Problem& problem, const Deadline& deadline) {
  return BalancedVoronoi(problem, deadline).run();
}

}  // namespace gridsweep
