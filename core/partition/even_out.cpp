#include "core/partition/even_out.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/breadth_first.hpp"

namespace gridsweep {

namespace {

/// Chains tried per robot before evening out gives up: a chain that moves
/// cells lowers the sum of squared misses, so the cap only ends runs that
/// keep meeting chains no cell can pass along.
constexpr int kChainsPerRobot = 40;

/// The eight cells around a cell, clockwise from the one above, so that
/// ring neighbours are 4-adjacent to each other.
constexpr std::array<Cell, 8> kRing{{{-1, 0}, {-1, 1}, {0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}, {-1, -1}}};

constexpr int kNoGroup = -1;
/// A sub-area the chain search has not reached yet (kNoOwner marks its root).
constexpr int kUnreached = kNoOwner - 1;

/// One chain: sub-areas in order, the first gives to the second, and so on.
using Chain = std::vector<int>;

class EvenOut {
 public:
  EvenOut(const Problem& problem, Partition& partition, const std::vector<double>& targets)
      : grid_(problem.grid()), owner_(partition.owner), targets_(targets), robots_(problem.robot_count()) {
    for (int r = 0; r < robots_; ++r) starts_.push_back(problem.start_index(r));
    seen_.assign(static_cast<std::size_t>(grid_.size()), 0);
    group_.assign(static_cast<std::size_t>(grid_.size()), kNoGroup);
    sizes_.assign(static_cast<std::size_t>(robots_), 0);
    cells_.resize(static_cast<std::size_t>(robots_));
    slot_.assign(static_cast<std::size_t>(grid_.size()), 0);
    contact_.assign(static_cast<std::size_t>(robots_) * static_cast<std::size_t>(robots_), 0);
    neighbours_.resize(static_cast<std::size_t>(robots_));
    for (int i = 0; i < grid_.size(); ++i) {
      const int r = owner_[static_cast<std::size_t>(i)];
      if (r == kNoOwner) continue;
      add_cell(r, i);
      std::array<int, 4> next{};
      const int n = grid_.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        const int s = owner_[static_cast<std::size_t>(j)];
        if (j > i && s != kNoOwner && s != r) touch(r, s, +1);
      }
    }
  }

  void run(const Deadline& deadline) {
    std::vector<bool> stuck(static_cast<std::size_t>(robots_), false);
    bool moved_since_retry = false;
    for (chains_ = 0; chains_ < kChainsPerRobot * robots_; ++chains_) {
      if (deadline.passed()) return;
      const int donor = largest_excess(stuck);
      if (donor == kNoOwner) {
        // Every donor is stuck, maybe only on pairs blocked a while ago:
        // once after any chain moved cells, they are all tried again.
        if (blocked_.empty() || !moved_since_retry) return;
        blocked_.clear();
        std::fill(stuck.begin(), stuck.end(), false);
        moved_since_retry = false;
        continue;
      }
      const Chain chain = chain_from(donor);
      if (chain.size() < 2) {
        stuck[static_cast<std::size_t>(donor)] = true;
        continue;
      }
      // A chain that moved nothing blocked one of its pairs, so the same
      // donor tries another way next.
      if (move_along(chain) == 0) continue;
      std::fill(stuck.begin(), stuck.end(), false);
      moved_since_retry = true;
    }
  }

 private:
  double excess(int r) const {
    return sizes_[static_cast<std::size_t>(r)] - targets_[static_cast<std::size_t>(r)];
  }

  /// The sub-area furthest over its target by more than one cell, among
  /// those not stuck; kNoOwner when there is none.
  int largest_excess(const std::vector<bool>& stuck) const {
    int best = kNoOwner;
    for (int r = 0; r < robots_; ++r) {
      if (stuck[static_cast<std::size_t>(r)] || excess(r) <= 1.0) continue;
      if (best == kNoOwner || excess(r) > excess(best)) best = r;
    }
    return best;
  }

  /// The fewest-hops chain from the donor to a sub-area under its target
  /// (the one furthest under among those as few hops away), over pairs of
  /// neighbours not found blocked; just the donor when none is reachable.
  Chain chain_from(int donor) {
    std::vector<int> parent(static_cast<std::size_t>(robots_), kUnreached);
    parent[static_cast<std::size_t>(donor)] = kNoOwner;
    std::vector<int> level{donor};
    // A sub-area a fraction of a cell under its target can take one cell
    // only; the chain goes on to one a cell or more under if there is one.
    int fractional = kNoOwner;
    while (!level.empty()) {
      std::vector<int> next;
      int end = kNoOwner;
      for (const int a : level) {
        for (const int b : neighbours_[static_cast<std::size_t>(a)]) {
          if (parent[static_cast<std::size_t>(b)] != kUnreached || is_blocked(a, b)) continue;
          parent[static_cast<std::size_t>(b)] = a;
          next.push_back(b);
          if (excess(b) < -1.0 && (end == kNoOwner || excess(b) < excess(end))) end = b;
          if (excess(b) < 0.0 && fractional == kNoOwner) fractional = b;
        }
      }
      if (end != kNoOwner) return chain_to(end, parent);
      level = std::move(next);
    }
    if (fractional != kNoOwner) return chain_to(fractional, parent);
    return {donor};
  }

  static Chain chain_to(int end, const std::vector<int>& parent) {
    Chain chain;
    for (int r = end; r != kNoOwner; r = parent[static_cast<std::size_t>(r)]) chain.push_back(r);
    std::reverse(chain.begin(), chain.end());
    return chain;
  }

  /// Moves cells along the chain from its far end back to the donor, each
  /// hop giving what the hop after it moved, so the sub-areas between keep
  /// their sizes: each gives first, then gets as much back from the hop
  /// before it (or less, when that hop moves less), so none is left holding
  /// cells it could not pass on (decision 0006). Returns the cells the
  /// donor gave.
  int move_along(const Chain& chain) {
    const double room = std::min(excess(chain.front()), -excess(chain.back()));
    int amount = std::max(1, static_cast<int>(room));
    for (std::size_t hop = chain.size() - 1; hop > 0 && amount > 0; --hop) {
      amount = give(chain[hop - 1], chain[hop], amount);
      if (amount == 0) blocked_[pair_key(chain[hop - 1], chain[hop])] = chains_ + robots_;
    }
    return amount;
  }

  /// Moves up to `amount` cells of `from` to its neighbour `to`, nearest to
  /// `to` first, growing the moved cells from their shared boundary so that
  /// `to` stays connected. A cell whose loss would cut cells off from
  /// `from`'s start takes them along when they fit the amount (half as
  /// much again, so that a room behind a doorway can move whole); otherwise
  /// it is passed over until a neighbour of it has moved. Returns the cells
  /// moved.
  int give(int from, int to, int amount) {
    const int slack = amount / 2;
    const int from_start = starts_[static_cast<std::size_t>(from)];
    std::vector<int> queue;
    for (const int c : cells_[static_cast<std::size_t>(from)]) {
      if (touches(c, to)) queue.push_back(c);
    }
    std::sort(queue.begin(), queue.end());
    int moved = 0;
    std::array<int, 4> next{};
    std::vector<int> moving;
    for (std::size_t head = 0; head < queue.size() && moved < amount; ++head) {
      const int c = queue[head];
      if (owner_[static_cast<std::size_t>(c)] != from || c == from_start) continue;
      moving.assign(1, c);
      if (!keeps_connected(c, from) && !cut_off_by(c, from, amount + slack - moved - 1, moving)) continue;
      for (const int m : moving) {
        set_owner(m, to);
        ++moved;
        const int n = grid_.free_neighbours(m, next);
        for (int k = 0; k < n; ++k) {
          const int j = next[static_cast<std::size_t>(k)];
          // A cell is queued again each time a neighbour moves, at most four
          // times, since it may have become movable.
          if (owner_[static_cast<std::size_t>(j)] == from) queue.push_back(j);
        }
      }
    }
    return moved;
  }

  /// Adds to `out` the cells of `region` that c's loss would cut off from
  /// the region's start and returns true, or returns false when they would
  /// be more than `limit`. Each side of c is searched only until it passes
  /// the limit or meets the start; only when two sides do is the whole
  /// region searched from its start, since they may join round an obstacle.
  bool cut_off_by(int c, int region, int limit, std::vector<int>& out) {
    ++generation_;
    seen_[static_cast<std::size_t>(c)] = generation_;
    group_[static_cast<std::size_t>(c)] = kNoGroup;
    const int start = starts_[static_cast<std::size_t>(region)];
    std::array<int, 4> sides{};
    const int n = grid_.free_neighbours(c, sides);
    int large = 0;
    const std::size_t kept = out.size();
    for (int k = 0; k < n; ++k) {
      const int side = sides[static_cast<std::size_t>(k)];
      if (owner_[static_cast<std::size_t>(side)] != region || seen(side)) continue;
      const std::size_t before = out.size();
      const int left = limit - static_cast<int>(out.size() - kept);
      const Side found =
          search_side(side, {.region = region, .start = start, .group = k, .limit = left}, out);
      if (found == Side::kCutOff) continue;
      out.resize(before);
      if (found == Side::kLarge) ++large;
    }
    if (large >= 2) {
      out.resize(kept);
      return cut_off_exactly(c, region, limit, out);
    }
    return static_cast<int>(out.size() - kept) <= limit;
  }

  bool seen(int cell) const { return seen_[static_cast<std::size_t>(cell)] == generation_; }

  enum class Side {
    kCutOff,  ///< all of it found, within the limit and without the start
    kLarge,   ///< past the limit, or with the start
    kJoined,  ///< it meets a side found large already: the same part
  };

  struct SideSearch {
    int region;
    int start;
    int group;  ///< marks this side's cells apart from the other sides'
    int limit;
  };

  /// Searches the cells of the region reached from `side` without crossing
  /// cells seen already, into `out`.
  Side search_side(int side, const SideSearch& search, std::vector<int>& out) {
    const std::size_t first = out.size();
    seen_[static_cast<std::size_t>(side)] = generation_;
    group_[static_cast<std::size_t>(side)] = search.group;
    out.push_back(side);
    std::array<int, 4> next{};
    for (std::size_t head = first; head < out.size(); ++head) {
      if (out[head] == search.start || static_cast<int>(out.size() - first) > search.limit)
        return Side::kLarge;
      const int n = grid_.free_neighbours(out[head], next);
      for (int k = 0; k < n; ++k) {
        const auto j = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
        if (owner_[j] != search.region) continue;
        if (seen(static_cast<int>(j))) {
          if (group_[j] != search.group && group_[j] != kNoGroup) return Side::kJoined;
          continue;
        }
        seen_[j] = generation_;
        group_[j] = search.group;
        out.push_back(static_cast<int>(j));
      }
    }
    return Side::kCutOff;
  }

  /// The whole region searched from its start without c: what it misses is
  /// cut off.
  bool cut_off_exactly(int c, int region, int limit, std::vector<int>& out) {
    ++generation_;
    seen_[static_cast<std::size_t>(c)] = generation_;
    group_[static_cast<std::size_t>(c)] = kNoGroup;
    std::vector<int>& reached = scratch_;
    reached.clear();
    const int start = starts_[static_cast<std::size_t>(region)];
    search_side(start, {.region = region, .start = kNoOwner, .group = kNoGroup, .limit = grid_.size()},
                reached);
    const std::size_t kept = out.size();
    for (const int cell : cells_[static_cast<std::size_t>(region)]) {
      if (cell != c && !seen(cell)) out.push_back(cell);
    }
    return static_cast<int>(out.size() - kept) <= limit;
  }

  /// The 3x3 test: the cells of `region` around c that share an edge with
  /// it are joined within the ring around c, so removing c cannot split
  /// the region.
  bool keeps_connected(int c, int region) const {
    const Cell at = grid_.cell(c);
    std::array<bool, 8> in{};
    for (std::size_t k = 0; k < kRing.size(); ++k) {
      const Cell n{at.row + kRing[k].row, at.col + kRing[k].col};
      in[k] = grid_.contains(n) && owner_[static_cast<std::size_t>(grid_.index(n))] == region;
    }
    // An edge neighbour starts a run of ring cells in the region unless the
    // corner before it and the edge neighbour before that are in it too.
    int runs = 0;
    for (std::size_t k = 0; k < 8; k += 2) {
      if (in[k] && !(in[(k + 7) % 8] && in[(k + 6) % 8])) ++runs;
    }
    // All eight in: one run with no start.
    if (runs == 0 && in[0]) runs = 1;
    return runs == 1;
  }

  bool touches(int c, int region) const {
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(c, next);
    for (int k = 0; k < n; ++k) {
      if (owner_[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])] == region) return true;
    }
    return false;
  }

  void set_owner(int c, int to) {
    const int from = owner_[static_cast<std::size_t>(c)];
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(c, next);
    for (int k = 0; k < n; ++k) {
      const int s = owner_[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])];
      if (s == kNoOwner) continue;
      if (s != from) touch(from, s, -1);
      if (s != to) touch(to, s, +1);
    }
    remove_cell(from, c);
    add_cell(to, c);
    owner_[static_cast<std::size_t>(c)] = to;
  }

  void add_cell(int r, int c) {
    auto& cells = cells_[static_cast<std::size_t>(r)];
    slot_[static_cast<std::size_t>(c)] = static_cast<int>(cells.size());
    cells.push_back(c);
    ++sizes_[static_cast<std::size_t>(r)];
  }

  void remove_cell(int r, int c) {
    auto& cells = cells_[static_cast<std::size_t>(r)];
    const int at = slot_[static_cast<std::size_t>(c)];
    cells[static_cast<std::size_t>(at)] = cells.back();
    slot_[static_cast<std::size_t>(cells.back())] = at;
    cells.pop_back();
    --sizes_[static_cast<std::size_t>(r)];
  }

  /// Counts the cell edges between two sub-areas, and keeps each one's list
  /// of neighbours as the counts rise from or fall to zero.
  void touch(int a, int b, int delta) {
    int& count = contact_[pair_key(a, b)];
    const bool was = count > 0;
    count += delta;
    contact_[pair_key(b, a)] = count;
    if (!was && count > 0) {
      neighbours_[static_cast<std::size_t>(a)].push_back(b);
      neighbours_[static_cast<std::size_t>(b)].push_back(a);
    } else if (was && count == 0) {
      drop(neighbours_[static_cast<std::size_t>(a)], b);
      drop(neighbours_[static_cast<std::size_t>(b)], a);
    }
  }

  static void drop(std::vector<int>& list, int value) {
    list.erase(std::find(list.begin(), list.end(), value));
  }

  std::size_t pair_key(int a, int b) const {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(robots_) + static_cast<std::size_t>(b);
  }

  bool is_blocked(int a, int b) const {
    const auto found = blocked_.find(pair_key(a, b));
    return found != blocked_.end() && chains_ < found->second;
  }

  const Grid& grid_;
  std::vector<int>& owner_;
  const std::vector<double>& targets_;
  int robots_;
  std::vector<int> sizes_;
  std::vector<std::vector<int>> cells_;  ///< each sub-area's cells, in no order
  std::vector<int> slot_;                ///< where a cell sits in its sub-area's list
  /// Edges between the cells of two sub-areas, robots x robots.
  std::vector<int> contact_;
  std::vector<std::vector<int>> neighbours_;
  /// Pairs (giver, receiver) where a hop moved nothing, and the chain from
  /// which they are tried again: as many chains later as there are robots,
  /// by when the shapes around them may have changed.
  std::unordered_map<std::size_t, int> blocked_;
  int chains_ = 0;
  std::vector<int> starts_;
  std::vector<std::uint32_t> seen_;  ///< == generation_: reached by the latest search
  std::uint32_t generation_ = 0;
  std::vector<int> scratch_;
  std::vector<int> group_;  ///< which side of the latest search reached a cell
};

}  // namespace

std::vector<double> fair_shares(const Problem& problem, const Partition& partition,
                                const std::vector<double>& weights) {
  const Grid& grid = problem.grid();
  // Which connected part of the owned cells each cell is in, and the cells
  // of each part.
  std::vector<int> part(static_cast<std::size_t>(grid.size()), kNoOwner);
  std::vector<int> cells_in_part;
  BreadthFirst search(grid);
  const auto owned = [&](int, int to) { return partition.owner_of(to) != kNoOwner; };
  for (int i = 0; i < grid.size(); ++i) {
    if (partition.owner_of(i) == kNoOwner || part[static_cast<std::size_t>(i)] != kNoOwner) continue;
    const int id = static_cast<int>(cells_in_part.size());
    const std::vector<int>& reached = search.search(std::span<const int>(&i, 1), owned);
    for (const int cell : reached) part[static_cast<std::size_t>(cell)] = id;
    cells_in_part.push_back(static_cast<int>(reached.size()));
  }
  std::vector<double> weight_in_part(cells_in_part.size(), 0.0);
  const auto part_of = [&](int r) {
    return static_cast<std::size_t>(part[static_cast<std::size_t>(problem.start_index(r))]);
  };
  for (int r = 0; r < problem.robot_count(); ++r)
    weight_in_part[part_of(r)] += weights[static_cast<std::size_t>(r)];
  std::vector<double> shares;
  for (int r = 0; r < problem.robot_count(); ++r) {
    const std::size_t p = part_of(r);
    shares.push_back(cells_in_part[p] * weights[static_cast<std::size_t>(r)] / weight_in_part[p]);
  }
  return shares;
}

std::vector<double> fair_shares(const Problem& problem, const Partition& partition) {
  std::vector<double> speeds;
  for (const Robot& robot : problem.robots()) speeds.push_back(robot.speed);
  return fair_shares(problem, partition, speeds);
}

void even_out(const Problem& problem, Partition& partition, const std::vector<double>& targets,
              const Deadline& deadline) {
  if (problem.robot_count() < 2) return;
  EvenOut(problem, partition, targets).run(deadline);
}

}  // namespace gridsweep
