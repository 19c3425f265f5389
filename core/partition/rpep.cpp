#include "core/partition/rpep.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/partition/exploration.hpp"

namespace gridsweep {

namespace {

struct Explorer {
  int current = 0;
  int previous = -1;
  bool blocked = false;
  /// Sub-area cells in claim order that may still border a free cell; a
  /// cell that borders none never will again (claims are final), so it is
  /// dropped for good.
  std::vector<int> frontier;
};

/// Path lengths over free cells (claimed or not) from one source cell, by a
/// breadth-first search that is extended a level at a time, on demand. This
/// search is RPEP's innermost loop, so it works on a copy of the grid with a
/// blocked border (no bounds checks) and one int per cell: base_ plus the
/// distance once reached, less than base_ before, and kBlocked, which reads
/// as reached, for obstacles.
class DistanceField {
 public:
  static constexpr int kUnreached = std::numeric_limits<int>::max();

  explicit DistanceField(const Grid& grid)
      : cols_(grid.cols()),
        width_(grid.cols() + 2),
        reached_(static_cast<std::size_t>((grid.rows() + 2) * width_), kBlocked),
        target_(reached_.size(), 0),
        span_(grid.size() + 1) {
    for (int i = 0; i < grid.size(); ++i) {
      if (grid.is_free(i)) reached_[padded(i)] = 0;
    }
  }

  int source() const { return source_; }

  void restart(int source) {
    source_ = source;
    // Distances stay below span_, so each search gets its own range of
    // values; when those run out, every free cell is reset once.
    if (base_ > kBlocked - 2 * span_) {
      for (int& value : reached_) value = value == kBlocked ? kBlocked : 0;
      base_ = 0;
    }
    base_ += span_;
    queue_.assign(1, static_cast<std::uint32_t>(padded(source)));
    head_ = 0;
    reached_[padded(source)] = base_;
  }

  int distance(int cell) const { return distance_at(padded(cell)); }

  bool exhausted() const { return head_ == queue_.size(); }
  /// The distance of the cells the next expand_level() expands.
  int next_level() const { return distance_at(queue_[head_]); }

  /// Marks the cells whose reaching expand_level() reports.
  void set_targets(const std::vector<int>& cells) {
    ++targets_;
    for (int cell : cells) target_[padded(cell)] = targets_;
  }

  /// Expands every cell at next_level(); returns the distance of the
  /// targets this reaches, kUnreached if it reaches none.
  int expand_level() {
    const int level = reached_[queue_[head_]];
    const std::array<std::ptrdiff_t, 4> steps{-static_cast<std::ptrdiff_t>(width_), 1,
                                              static_cast<std::ptrdiff_t>(width_), -1};
    int found = kUnreached;
    while (head_ < queue_.size() && reached_[queue_[head_]] == level) {
      const std::size_t at = queue_[head_++];
      for (std::ptrdiff_t step : steps) {
        const std::size_t next = at + static_cast<std::size_t>(step);
        if (reached_[next] >= base_) continue;
        reached_[next] = level + 1;
        queue_.push_back(static_cast<std::uint32_t>(next));
        if (target_[next] == targets_) found = level + 1 - base_;
      }
    }
    return found;
  }

 private:
  static constexpr int kBlocked = std::numeric_limits<int>::max();

  std::size_t padded(int cell) const {
    const int row = cell / cols_;
    const int index = (row + 1) * width_ + (cell - row * cols_) + 1;
    return static_cast<std::size_t>(index);
  }
  int distance_at(std::size_t at) const {
    const int value = reached_[at];
    return value >= base_ && value != kBlocked ? value - base_ : kUnreached;
  }

  int cols_;
  int width_;
  std::vector<int> reached_;
  std::vector<int> target_;
  int span_;
  int base_ = 0;
  std::vector<std::uint32_t> queue_;  ///< reached cells in order; from head_ on, still to expand
  std::size_t head_ = 0;
  int source_ = -1;
  int targets_ = 0;
};

class Rpep {
 public:
  Rpep(const Problem& problem, const RpepParams& params, const Deadline& deadline)
      : grid_(problem.grid()),
        params_(params),
        deadline_(deadline),
        owner_(static_cast<std::size_t>(grid_.size()), kNoOwner),
        unclaimed_(static_cast<std::size_t>(grid_.size()), 0),
        mark_(static_cast<std::size_t>(grid_.size()), 0),
        field_(grid_),
        distances_(grid_),
        explorers_(problem) {
    for (int i = 0; i < grid_.size(); ++i) {
      if (!grid_.is_free(i)) continue;
      unclaimed_[static_cast<std::size_t>(i)] = 1;
      const Cell c = grid_.cell(i);
      ++remaining_;
      sum_row_ += c.row;
      sum_col_ += c.col;
    }
    robots_.resize(static_cast<std::size_t>(problem.robot_count()));
    for (int r = 0; r < problem.robot_count(); ++r) {
      robots_[static_cast<std::size_t>(r)].current = problem.start_index(r);
      claim(r, problem.start_index(r));
    }
  }

  Partition run() {
    bool active = true;
    while (active && remaining_ > 0) {
      deadline_.check();
      active = false;
      for (int r = 0; r < static_cast<int>(robots_.size()) && remaining_ > 0; ++r) {
        if (robots_[static_cast<std::size_t>(r)].blocked) continue;
        step(r);
        active = active || !robots_[static_cast<std::size_t>(r)].blocked;
      }
    }
    return Partition{std::move(owner_)};
  }

 private:
  bool unclaimed(int i) const { return unclaimed_[static_cast<std::size_t>(i)] != 0; }

  void claim(int r, int i) {
    owner_[static_cast<std::size_t>(i)] = r;
    unclaimed_[static_cast<std::size_t>(i)] = 0;
    robots_[static_cast<std::size_t>(r)].frontier.push_back(i);
    const Cell c = grid_.cell(i);
    --remaining_;
    sum_row_ -= c.row;
    sum_col_ -= c.col;
  }

  void move_to(int r, int from, int to) {
    Explorer& e = robots_[static_cast<std::size_t>(r)];
    claim(r, to);
    e.previous = from;
    e.current = to;
    explorers_.move(r, grid_.cell(to));
  }

  void step(int r) {
    if (free_step(r)) return;
    if (pseudo_blocked_step(r)) return;
    robots_[static_cast<std::size_t>(r)].blocked = true;
  }

  /// Free state: a free neighbour of the exploration cell, chosen by RF.
  bool free_step(int r) {
    const Explorer& e = robots_[static_cast<std::size_t>(r)];
    std::vector<int>& candidates = free_candidates_;
    candidates.clear();
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(e.current, next);
    for (int k = 0; k < n; ++k) {
      if (unclaimed(next[static_cast<std::size_t>(k)]))
        candidates.push_back(next[static_cast<std::size_t>(k)]);
    }
    if (candidates.empty()) return false;
    // The reward only ranks candidates, so a lone one needs none.
    if (candidates.size() == 1) {
      move_to(r, e.current, candidates.front());
      return true;
    }
    const detail::RewardInput in{&grid_,     &distances_,         e.current,
                                 e.previous, &explorers_.cells(), r,
                                 params_.k1, params_.k2,          explorers_.sum_at_least(r)};
    const detail::RewardChoice choice = detail::choose_by_reward(in, candidates);
    explorers_.summed(r, choice.largest_sum, grid_.cell(candidates[choice.largest_at]));
    move_to(r, e.current, candidates[choice.index]);
    return true;
  }

  /// Pseudo-blocking state: the free cell bordering the sub-area that is
  /// nearest (by path length) to g_FG, ties to the lower cell index.
  bool pseudo_blocked_step(int r) {
    const Explorer& e = robots_[static_cast<std::size_t>(r)];
    const int candidate = ++stamp_;
    candidates_.clear();
    std::array<int, 4> next{};
    prune_frontier(r);
    for (int cell : e.frontier) {
      const int n = grid_.free_neighbours(cell, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (unclaimed(j) && mark_[static_cast<std::size_t>(j)] != candidate) {
          mark_[static_cast<std::size_t>(j)] = candidate;
          candidates_.push_back(j);
        }
      }
    }
    if (candidates_.empty()) return false;
    const int goal = goal_cell();
    const int at_best = nearest_marked(goal);
    if (at_best < 0) {
      const int best = closest_in_straight_line(e, goal);
      move_to(r, owned_neighbour(r, best), best);
      return true;
    }
    // Ties go to the candidate met first along the sub-area in claim order,
    // which favours cells near where the robot began.
    for (int cell : e.frontier) {
      const int n = grid_.free_neighbours(cell, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (mark_[static_cast<std::size_t>(j)] == at_best) {
          move_to(r, cell, j);
          return true;
        }
      }
    }
    return false;
  }

  void prune_frontier(int r) {
    std::array<int, 4> next{};
    std::erase_if(robots_[static_cast<std::size_t>(r)].frontier, [&](int cell) {
      const int n = grid_.free_neighbours(cell, next);
      for (int k = 0; k < n; ++k) {
        if (unclaimed(next[static_cast<std::size_t>(k)])) return false;
      }
      return true;
    });
  }

  /// The candidates nearest to goal by path length over free cells (claimed
  /// or not) are re-marked with the returned stamp; -1 when none is
  /// reachable. Those distances depend on the grid alone, and g_FG stays the
  /// same over many steps, so one search from it is kept and extended only
  /// as far as a step needs: the result is the one a fresh search stopping
  /// at the first distance holding a candidate gives.
  int nearest_marked(int goal) {
    if (goal != field_.source()) field_.restart(goal);
    field_.set_targets(candidates_);
    int best_distance = kUnreached;
    for (int j : candidates_) best_distance = std::min(best_distance, field_.distance(j));
    // Every cell at distance d is known once the next cell to expand is at
    // distance d or more: then no unknown candidate can tie the best.
    while (!field_.exhausted() && (best_distance == kUnreached || field_.next_level() < best_distance)) {
      best_distance = std::min(best_distance, field_.expand_level());
    }
    if (best_distance == kUnreached) return -1;
    const int at_best = ++stamp_;
    for (int j : candidates_) {
      if (field_.distance(j) == best_distance) mark_[static_cast<std::size_t>(j)] = at_best;
    }
    return at_best;
  }

  /// When g_FG lies in another connected region than every candidate, the
  /// candidate nearest it in a straight line.
  int closest_in_straight_line(const Explorer& e, int goal) const {
    const Cell g = grid_.cell(goal);
    int best = -1;
    long long best_d2 = std::numeric_limits<long long>::max();
    std::array<int, 4> next{};
    for (int cell : e.frontier) {
      const int n = grid_.free_neighbours(cell, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (!unclaimed(j)) continue;
        const Cell c = grid_.cell(j);
        const long long d2 = static_cast<long long>(c.row - g.row) * (c.row - g.row) +
                             static_cast<long long>(c.col - g.col) * (c.col - g.col);
        if (d2 < best_d2 || (d2 == best_d2 && j < best)) {
          best_d2 = d2;
          best = j;
        }
      }
    }
    return best;
  }

  /// A cell of robot r's sub-area next to cell: the exploration's new
  /// "previous" cell, so RFA sees the direction it entered from.
  int owned_neighbour(int r, int cell) const {
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(cell, next);
    for (int k = 0; k < n; ++k) {
      const int j = next[static_cast<std::size_t>(k)];
      if (owner_[static_cast<std::size_t>(j)] == r) return j;
    }
    return -1;
  }

  /// g_FG: the unclaimed free cell nearest the centroid of all unclaimed
  /// free cells, ties to the lower index. Searched in growing square rings
  /// around the centroid, since it is almost always close by; only the
  /// ring's cells inside the grid are visited, in the ring's order.
  int goal_cell() const {
    Nearest nearest{sum_row_ / remaining_, sum_col_ / remaining_};
    const int r0 = static_cast<int>(std::lround(nearest.row));
    const int c0 = static_cast<int>(std::lround(nearest.col));
    const int max_ring = std::max(grid_.rows(), grid_.cols());
    for (int ring = 0; ring <= max_ring; ++ring) {
      if (nearest.best >= 0 && ring - 1 > std::sqrt(nearest.best_d2) + 1) break;
      const int col_lo = std::max(0, c0 - ring);
      const int col_hi = std::min(grid_.cols() - 1, c0 + ring);
      for (int row = std::max(0, r0 - ring); row <= std::min(grid_.rows() - 1, r0 + ring); ++row) {
        if (ring == 0 || row == r0 - ring || row == r0 + ring) {
          for (int col = col_lo; col <= col_hi; ++col) consider(nearest, row, col);
          continue;
        }
        if (c0 - ring >= 0) consider(nearest, row, c0 - ring);
        if (c0 + ring < grid_.cols()) consider(nearest, row, c0 + ring);
      }
    }
    return nearest.best;
  }

  struct Nearest {
    double row;
    double col;
    int best = -1;
    double best_d2 = std::numeric_limits<double>::max();
  };

  void consider(Nearest& nearest, int row, int col) const {
    const int i = grid_.index({row, col});
    if (!unclaimed(i)) return;
    const double d2 = (row - nearest.row) * (row - nearest.row) + (col - nearest.col) * (col - nearest.col);
    if (d2 < nearest.best_d2 - 1e-9 || (std::abs(d2 - nearest.best_d2) <= 1e-9 && i < nearest.best)) {
      nearest.best_d2 = d2;
      nearest.best = i;
    }
  }

  const Grid& grid_;
  RpepParams params_;
  const Deadline& deadline_;
  std::vector<int> owner_;
  std::vector<char> unclaimed_;  ///< free and not yet claimed, per cell
  std::vector<Explorer> robots_;
  std::vector<int> free_candidates_;  ///< free_step's, kept so that a step allocates nothing
  int remaining_ = 0;
  double sum_row_ = 0.0;
  double sum_col_ = 0.0;
  std::vector<int> mark_;  ///< stamp per cell: candidate of the current PBS step
  std::vector<int> candidates_;
  int stamp_ = 0;
  static constexpr int kUnreached = DistanceField::kUnreached;
  DistanceField field_;  ///< from g_FG
  detail::EuclideanDistances distances_;
  /// The exploration cells as cells, and bounds that let most free steps
  /// skip the reward's sums.
  detail::ExplorerCells explorers_;
};

}  // namespace

Partition partition_rpep(const Problem& problem, const RpepParams& params, const Deadline& deadline) {
  return Rpep(problem, params, deadline).run();
}

}  // namespace gridsweep
