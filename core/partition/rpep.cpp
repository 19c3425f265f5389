#include "core/partition/rpep.hpp"

#include <cmath>
#include <algorithm>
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

class Rpep {
 public:
  Rpep(const Problem& problem, const RpepParams& params, const Deadline& deadline)
      : grid_(problem.grid()),
        params_(params),
        deadline_(deadline),
        owner_(static_cast<std::size_t>(grid_.size()), kNoOwner),
        mark_(static_cast<std::size_t>(grid_.size()), 0),
        field_seen_(static_cast<std::size_t>(grid_.size()), 0),
        field_dist_(static_cast<std::size_t>(grid_.size()), 0) {
    for (int i = 0; i < grid_.size(); ++i) {
      if (!grid_.is_free(i)) continue;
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
  bool unclaimed(int i) const { return grid_.is_free(i) && owner_[static_cast<std::size_t>(i)] == kNoOwner; }

  void claim(int r, int i) {
    owner_[static_cast<std::size_t>(i)] = r;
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
  }

  void step(int r) {
    if (free_step(r)) return;
    if (pseudo_blocked_step(r)) return;
    robots_[static_cast<std::size_t>(r)].blocked = true;
  }

  /// Free state: a free neighbour of the exploration cell, chosen by RF.
  bool free_step(int r) {
    const Explorer& e = robots_[static_cast<std::size_t>(r)];
    std::vector<int> candidates;
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(e.current, next);
    for (int k = 0; k < n; ++k) {
      if (unclaimed(next[static_cast<std::size_t>(k)]))
        candidates.push_back(next[static_cast<std::size_t>(k)]);
    }
    if (candidates.empty()) return false;
    others_.clear();
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (static_cast<int>(j) != r) others_.push_back(robots_[j].current);
    }
    const detail::RewardInput in{&grid_, e.current, e.previous, &others_, params_.k1, params_.k2};
    move_to(r, e.current, candidates[detail::best_reward(in, candidates)]);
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
    const int at_best = nearest_marked(goal, candidate);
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
  /// same over many steps, so one breadth-first search from it is kept and
  /// extended only as far as a step needs: the result is the one a fresh
  /// search stopping at the first distance holding a candidate gives.
  int nearest_marked(int goal, int candidate) {
    if (goal != field_goal_) restart_field(goal);
    int best_distance = kUnreached;
    for (int j : candidates_) best_distance = std::min(best_distance, field_distance(j));
    // Every cell at distance d is known once the next cell to expand is at
    // distance d or more: then no unknown candidate can tie the best.
    while (field_head_ < field_queue_.size() &&
           (best_distance == kUnreached || field_distance(field_queue_[field_head_]) < best_distance)) {
      best_distance = std::min(best_distance, expand_field_level(candidate));
    }
    if (best_distance == kUnreached) return -1;
    const int at_best = ++stamp_;
    for (int j : candidates_) {
      if (field_distance(j) == best_distance) mark_[static_cast<std::size_t>(j)] = at_best;
    }
    return at_best;
  }

  void restart_field(int goal) {
    field_goal_ = goal;
    ++field_stamp_;
    field_queue_.assign(1, goal);
    field_head_ = 0;
    field_seen_[static_cast<std::size_t>(goal)] = field_stamp_;
    field_dist_[static_cast<std::size_t>(goal)] = 0;
  }

  int field_distance(int i) const {
    const auto at = static_cast<std::size_t>(i);
    return field_seen_[at] == field_stamp_ ? field_dist_[at] : kUnreached;
  }

  /// Expands every queued cell of the nearest queued distance; returns the
  /// distance of the nearest candidate this reaches, kUnreached if none.
  int expand_field_level(int candidate) {
    const int level = field_distance(field_queue_[field_head_]);
    int reached = kUnreached;
    std::array<int, 4> next{};
    while (field_head_ < field_queue_.size() && field_distance(field_queue_[field_head_]) == level) {
      const int i = field_queue_[field_head_++];
      const int n = grid_.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const auto j = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
        if (field_seen_[j] == field_stamp_) continue;
        field_seen_[j] = field_stamp_;
        field_dist_[j] = level + 1;
        field_queue_.push_back(static_cast<int>(j));
        if (mark_[j] == candidate) reached = level + 1;
      }
    }
    return reached;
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
  /// around the centroid, since it is almost always close by.
  int goal_cell() const {
    const double cr = sum_row_ / remaining_;
    const double cc = sum_col_ / remaining_;
    const int r0 = static_cast<int>(std::lround(cr));
    const int c0 = static_cast<int>(std::lround(cc));
    int best = -1;
    double best_d2 = std::numeric_limits<double>::max();
    const int max_ring = std::max(grid_.rows(), grid_.cols());
    for (int ring = 0; ring <= max_ring; ++ring) {
      if (best >= 0 && ring - 1 > std::sqrt(best_d2) + 1) break;
      for (int row = r0 - ring; row <= r0 + ring; ++row) {
        const bool edge_row = row == r0 - ring || row == r0 + ring;
        for (int col = c0 - ring; col <= c0 + ring; col += (edge_row || ring == 0) ? 1 : 2 * ring) {
          const Cell c{row, col};
          if (!grid_.contains(c) || !unclaimed(grid_.index(c))) continue;
          const double d2 = (row - cr) * (row - cr) + (col - cc) * (col - cc);
          const int i = grid_.index(c);
          if (d2 < best_d2 - 1e-9 || (std::abs(d2 - best_d2) <= 1e-9 && i < best)) {
            best_d2 = d2;
            best = i;
          }
        }
      }
    }
    return best;
  }

  const Grid& grid_;
  RpepParams params_;
  const Deadline& deadline_;
  std::vector<int> owner_;
  std::vector<Explorer> robots_;
  std::vector<int> others_;
  int remaining_ = 0;
  double sum_row_ = 0.0;
  double sum_col_ = 0.0;
  std::vector<int> mark_;  ///< stamp per cell: candidate of the current PBS step
  std::vector<int> candidates_;
  int stamp_ = 0;
  /// The breadth-first search from g_FG (field_goal_): a cell's distance is
  /// known when its field_seen_ equals field_stamp_; field_queue_ from
  /// field_head_ on is still to be expanded.
  static constexpr int kUnreached = std::numeric_limits<int>::max();
  int field_goal_ = -1;
  int field_stamp_ = 0;
  std::vector<int> field_seen_;
  std::vector<int> field_dist_;
  std::vector<int> field_queue_;
  std::size_t field_head_ = 0;
};

}  // namespace

Partition partition_rpep(const Problem& problem, const RpepParams& params, const Deadline& deadline) {
  return Rpep(problem, params, deadline).run();
}

}  // namespace gridsweep
