#include "core/partition/redistribute.hpp"

#include <algorithm>
#include <bit>
#include <deque>
#include <limits>

#include "core/partition/exploration.hpp"

namespace gridsweep {

namespace {

/// The 3x3 ring around a cell, clockwise from the top-left corner; side
/// cells have odd positions.
inline constexpr std::array<Cell, 8> kRing{
    {{-1, -1}, {-1, 0}, {-1, 1}, {0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}}};

/// Whether a cell's owned ring cells (bit k for ring position k) stay
/// connected to each other without the cell: there is no gap, or at most one
/// of the arcs of owned cells holds a side cell (only those touch the cell).
constexpr bool ring_stays_connected(unsigned owned) {
  const auto in = [owned](unsigned k) { return ((owned >> (k % 8)) & 1U) != 0; };
  int arcs_with_side = 0;
  for (unsigned k = 0; k < 8; ++k) {
    if (!in(k) || in(k + 7)) continue;
    bool has_side = false;
    for (unsigned m = k; m < k + 8 && in(m); ++m) has_side = has_side || (m % 2 == 1);
    arcs_with_side += has_side ? 1 : 0;
  }
  return owned == 0xFFU || arcs_with_side <= 1;
}

constexpr std::array<bool, 256> kRingStaysConnected = [] {
  std::array<bool, 256> table{};
  for (unsigned owned = 0; owned < 256; ++owned) table[owned] = ring_stays_connected(owned);
  return table;
}();

/// Each cell's free 4-neighbours and in-grid ring cells as bit masks, built
/// once, so that the hot loops step to a neighbour by an offset instead of a
/// division and bounds checks.
class Neighbourhoods {
 public:
  explicit Neighbourhoods(const Grid& grid)
      : free4_(static_cast<std::size_t>(grid.size()), 0), inside8_(static_cast<std::size_t>(grid.size()), 0) {
    const int cols = grid.cols();
    for (std::size_t k = 0; k < 4; ++k) step4_[k] = kSteps[k].row * cols + kSteps[k].col;
    for (std::size_t k = 0; k < 8; ++k) step8_[k] = kRing[k].row * cols + kRing[k].col;
    for (int i = 0; i < grid.size(); ++i) {
      const Cell c = grid.cell(i);
      for (std::size_t k = 0; k < 4; ++k) {
        if (grid.is_free({c.row + kSteps[k].row, c.col + kSteps[k].col}))
          free4_[static_cast<std::size_t>(i)] |= 1U << k;
      }
      for (std::size_t k = 0; k < 8; ++k) {
        if (grid.contains({c.row + kRing[k].row, c.col + kRing[k].col}))
          inside8_[static_cast<std::size_t>(i)] |= 1U << k;
      }
    }
  }

  /// Grid::free_neighbours, in the same order.
  int free_neighbours(int i, std::array<int, 4>& out) const {
    const unsigned mask = free4_[static_cast<std::size_t>(i)];
    std::size_t n = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      if ((mask >> k) & 1U) out[n++] = i + step4_[k];
    }
    return static_cast<int>(n);
  }

  /// Bit k set when the cell kSteps[k] away from i is free.
  unsigned free_mask(int i) const { return free4_[static_cast<std::size_t>(i)]; }
  /// The index offset of kSteps[k].
  int step(unsigned k) const { return step4_[k]; }

  /// The ring cells of i inside the grid; returns how many.
  int ring_cells(int i, std::array<int, 9>& out) const {
    const unsigned mask = inside8_[static_cast<std::size_t>(i)];
    std::size_t n = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      if ((mask >> k) & 1U) out[n++] = i + step8_[k];
    }
    return static_cast<int>(n);
  }

  /// Bit k set when ring cell k of i lies in the grid and owner gives it r.
  unsigned ring_owned_by(int i, int r, const std::vector<int>& owner) const {
    const unsigned mask = inside8_[static_cast<std::size_t>(i)];
    unsigned owned = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      if (((mask >> k) & 1U) == 0) continue;
      const int cell = i + step8_[k];
      if (owner[static_cast<std::size_t>(cell)] == r) owned |= 1U << k;
    }
    return owned;
  }

 private:
  std::vector<unsigned char> free4_;
  std::vector<unsigned char> inside8_;
  std::array<int, 4> step4_{};
  std::array<int, 8> step8_{};
};

/// One sub-area next to another, as the giver test of chain_to_larger sees
/// it, counted over the pairs (cell of the other, non-start cell of this one
/// next to it).
struct Neighbour {
  int area = 0;
  int simple_pairs = 0;            ///< pairs whose cell of this one passes the 3x3 test
  std::vector<int> cells_to_test;  ///< this one's cells of the other pairs, once per pair
};

/// A cell on the articulation search's stack.
struct DfsFrame {
  int cell;
  int parent;
  unsigned pending;  ///< free neighbours not yet looked at, as kSteps bits
  int order;         ///< when the search reached the cell
  int low;           ///< the earliest order reachable from the cell's subtree by one back edge
};

/// A cell a receiver could take, by its squared distance to the receiver's
/// start, and the receiver's cell next to it.
struct Candidate {
  long long d2;
  int cell;
  int from;
  bool operator<(const Candidate& o) const { return d2 != o.d2 ? d2 < o.d2 : cell < o.cell; }
};

class Redistribution {
 public:
  Redistribution(const Problem& problem, Partition& partition, const Deadline& deadline)
      : problem_(problem),
        grid_(problem.grid()),
        neighbourhoods_(grid_),
        distances_(grid_),
        explorers_(problem),
        owner_(partition.owner),
        deadline_(deadline) {
    const int n = problem.robot_count();
    sizes_ = partition.area_sizes(n);
    for (int r = 0; r < n; ++r) by_size_.push_back(r);
    cells_.resize(static_cast<std::size_t>(n));
    is_start_.assign(static_cast<std::size_t>(grid_.size()), 0);
    cuts_valid_.assign(static_cast<std::size_t>(n), false);
    has_given_.assign(static_cast<std::size_t>(n), false);
    neighbours_.resize(static_cast<std::size_t>(n));
    skip_until_.assign(static_cast<std::size_t>(n), 0);
    is_cut_.assign(static_cast<std::size_t>(grid_.size()), 0);
    order_.assign(static_cast<std::size_t>(grid_.size()), -1);
    on_boundary_.assign(static_cast<std::size_t>(grid_.size()), 0);
    for (int i = 0; i < grid_.size(); ++i) {
      if (owner(i) >= 0) cells_[static_cast<std::size_t>(owner(i))].push_back(i);
      update_boundary(i);
    }
    for (int r = 0; r < n; ++r) {
      explore_.push_back(problem.start_index(r));
      previous_.push_back(-1);
      is_start_[static_cast<std::size_t>(problem.start_index(r))] = 1;
    }
    std::array<int, 4> next{};
    for (int i = 0; i < grid_.size(); ++i) {
      const int m = owner(i) >= 0 ? neighbourhoods_.free_neighbours(i, next) : 0;
      for (int k = 0; k < m; ++k) count_pair(i, next[static_cast<std::size_t>(k)], 1);
    }
    long long total = 0;
    for (int s : sizes_) total += s;
    mean_ = static_cast<double>(total) / n;
  }

  void run() {
    // Each successful move lowers the sum of squared sizes, so this ends;
    // the cap only guards against a bug turning into a hang.
    const long long cap = 8LL * grid_.size() + 64;
    const long long budget = kWorkPerCell * grid_.free_count();
    for (long long moves = 0; moves < cap && work_ < budget; ++moves) {
      if ((moves & 63) == 0) deadline_.check();
      if (!move_one_cell()) return;
      ++moves_;
    }
  }

 private:
  int robots() const { return static_cast<int>(sizes_.size()); }
  int owner(int i) const { return owner_[static_cast<std::size_t>(i)]; }
  int size(int r) const { return sizes_[static_cast<std::size_t>(r)]; }

  /// Receivers are tried smallest first; the first one that can grow, by a
  /// direct transfer or along a chain of sub-areas, does.
  bool move_one_cell() {
    sort_by_size();
    // A receiver that could not grow is skipped for a while: retrying it
    // after every move would cost a scan of its sub-area each time. When
    // only skipped receivers are left, each gets one more try before the end.
    for (bool retry_skipped : {false, true}) {
      for (int receiver : by_size_) {
        if (mean_ - size(receiver) < 1.0) break;
        auto& until = skip_until_[static_cast<std::size_t>(receiver)];
        if (!retry_skipped && moves_ < until) continue;
        if (take_from_larger_neighbour(receiver) || take_along_chain(receiver)) return true;
        until = moves_ + kSkipMoves;
      }
    }
    return false;
  }

  /// Orders by_size_ by size, then robot index (what a stable sort of the
  /// robots by size gives). A move changes two sizes by one, so the order
  /// is kept from move to move and an insertion sort mends it in about one
  /// pass, where sorting afresh cost O(robots log robots) a move.
  void sort_by_size() {
    const auto before = [&](int a, int b) { return size(a) != size(b) ? size(a) < size(b) : a < b; };
    for (std::size_t k = 1; k < by_size_.size(); ++k) {
      const int r = by_size_[k];
      std::size_t j = k;
      for (; j > 0 && before(r, by_size_[j - 1]); --j) by_size_[j] = by_size_[j - 1];
      by_size_[j] = r;
    }
  }

  bool take_from_larger_neighbour(int receiver) {
    const int floor_size = size(receiver) + 2;
    return take_cell(receiver, [&](int donor) { return size(donor) >= floor_size; });
  }

  /// When no neighbour is larger enough, a cell moves along the shortest
  /// chain receiver <- a <- b <- ... <- donor of adjacent sub-areas, so that
  /// only the two ends change size.
  bool take_along_chain(int receiver) {
    const std::vector<int> chain = chain_to_larger(receiver);
    if (chain.size() < 3) return false;
    // Move from the donor end first, so that every intermediate sub-area
    // gains before it gives and none of them is ever emptied.
    for (std::size_t k = chain.size() - 1; k >= 1; --k) {
      const int to = chain[k - 1];
      const int from = chain[k];
      if (!take_cell(to, [&](int donor) { return donor == from; })) return k != chain.size() - 1;
    }
    return true;
  }

  /// BFS over sub-areas from the receiver, along "b can give a cell to a"
  /// links only, to the nearest sub-area at least two cells larger.
  std::vector<int> chain_to_larger(int receiver) {
    std::vector<int> parent(static_cast<std::size_t>(robots()), -2);
    parent[static_cast<std::size_t>(receiver)] = -1;
    std::deque<int> queue{receiver};
    while (!queue.empty()) {
      const int a = queue.front();
      queue.pop_front();
      if (a != receiver && size(a) >= size(receiver) + 2) {
        std::vector<int> chain;
        for (int v = a; v != -1; v = parent[static_cast<std::size_t>(v)]) chain.push_back(v);
        std::reverse(chain.begin(), chain.end());
        return chain;
      }
      for (int b : givers_to(a, parent)) {
        parent[static_cast<std::size_t>(b)] = a;
        queue.push_back(b);
      }
    }
    return {};
  }

  /// Sub-areas not yet reached (parent -2) that own a movable cell next to
  /// a, in index order. The 3x3 test settles most of them; the articulation
  /// search, which costs a scan of the giver, runs only for the rest.
  std::vector<int> givers_to(int a, const std::vector<int>& parent) {
    // The budget is counted in the scan units of the search that looked at
    // every cell of a on each call, whatever the cache saves, so that where
    // redistribution stops, and so the partition, stays the same.
    work_ += 2 * static_cast<long long>(live_cells(a).size());
    std::vector<int> givers;
    for (const Neighbour& b : neighbours_[static_cast<std::size_t>(a)]) {
      if (parent[static_cast<std::size_t>(b.area)] != -2) continue;
      if (b.simple_pairs > 0 || has_non_cut_cell(b)) givers.push_back(b.area);
    }
    return givers;
  }

  bool has_non_cut_cell(const Neighbour& b) {
    if (!cuts_valid_[static_cast<std::size_t>(b.area)]) find_articulation_points(b.area);
    return std::any_of(b.cells_to_test.begin(), b.cells_to_test.end(),
                       [&](int j) { return is_cut_[static_cast<std::size_t>(j)] == 0; });
  }

  /// Adds (delta 1) or removes (-1) the pair of `from` and its neighbour
  /// `cell` in the neighbours_ of from's sub-area, which lists the sub-areas
  /// owning a non-start cell next to it in index order.
  void count_pair(int from, int cell, int delta) {
    const int a = owner(from);
    const int b = owner(cell);
    if (a < 0 || b < 0 || a == b || is_start_[static_cast<std::size_t>(cell)]) return;
    auto& list = neighbours_[static_cast<std::size_t>(a)];
    auto at = std::lower_bound(list.begin(), list.end(), b,
                               [](const Neighbour& n, int area) { return n.area < area; });
    if (at == list.end() || at->area != b) at = list.insert(at, Neighbour{b, 0, {}});
    if (locally_simple(b, cell)) {
      at->simple_pairs += delta;
    } else if (delta > 0) {
      at->cells_to_test.push_back(cell);
    } else {
      at->cells_to_test.erase(std::find(at->cells_to_test.begin(), at->cells_to_test.end(), cell));
    }
    if (at->simple_pairs == 0 && at->cells_to_test.empty()) list.erase(at);
  }

  /// Every pair a transfer of cell can change: those whose second cell is
  /// cell or has it in its 3x3 ring.
  void count_pairs_around(int cell, int delta) {
    std::array<int, 9> around{};
    const int m = neighbourhoods_.ring_cells(cell, around);
    around[static_cast<std::size_t>(m)] = cell;
    std::array<int, 4> next{};
    for (int k = 0; k <= m; ++k) {
      const int j = around[static_cast<std::size_t>(k)];
      if (owner(j) < 0) continue;
      const int n = neighbourhoods_.free_neighbours(j, next);
      for (int q = 0; q < n; ++q) count_pair(next[static_cast<std::size_t>(q)], j, delta);
    }
  }

  /// Takes one cell into receiver from a donor that allows(donor): first
  /// by the free-state rule from the receiver's exploration cell, else (the
  /// pseudo-blocking rule) the movable boundary cell nearest the receiver's
  /// start, which keeps the sub-area compact and its paths short.
  template <typename Allows>
  bool take_cell(int receiver, Allows allows) {
    std::vector<int> candidates;
    std::array<int, 4> next{};
    const int current = explore_[static_cast<std::size_t>(receiver)];
    const int n = neighbourhoods_.free_neighbours(current, next);
    for (int k = 0; k < n; ++k) {
      const int j = next[static_cast<std::size_t>(k)];
      // Only the 3x3 test here: the full articulation search is left to the
      // fallback, which needs it far less often.
      const int donor = owner(j);
      if (donor >= 0 && donor != receiver && allows(donor) && !is_start_[static_cast<std::size_t>(j)] &&
          locally_simple(donor, j)) {
        candidates.push_back(j);
      }
    }
    if (!candidates.empty()) {
      const detail::RewardInput in{&grid_,
                                   &distances_,
                                   current,
                                   previous_[static_cast<std::size_t>(receiver)],
                                   &explorers_.cells(),
                                   receiver,
                                   0.5,
                                   0.5,
                                   explorers_.sum_at_least(receiver)};
      const detail::RewardChoice choice = detail::choose_by_reward(in, candidates);
      explorers_.summed(receiver, choice.largest_sum, grid_.cell(candidates[choice.largest_at]));
      transfer(receiver, current, candidates[choice.index]);
      return true;
    }
    return take_nearest_to_start(receiver, allows);
  }

  template <typename Allows>
  bool take_nearest_to_start(int receiver, Allows allows) {
    // Candidates are sorted by distance first and checked for connectivity
    // only then, since that check is the expensive part.
    const Cell start = grid_.cell(problem_.start_index(receiver));
    std::vector<Candidate>& candidates = near_start_;
    candidates.clear();
    std::array<int, 4> next{};
    work_ += static_cast<long long>(live_cells(receiver).size());
    for (int i : live_cells(receiver)) {
      // Inner cells give no candidate; the list order of the rest decides
      // which of two equal candidates the sort puts first.
      if (on_boundary_[static_cast<std::size_t>(i)] == 0) continue;
      const int n = neighbourhoods_.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        const int donor = owner(j);
        if (donor < 0 || donor == receiver || !allows(donor)) continue;
        const Cell c = grid_.cell(j);
        candidates.push_back({static_cast<long long>(c.row - start.row) * (c.row - start.row) +
                                  static_cast<long long>(c.col - start.col) * (c.col - start.col),
                              j, i});
      }
    }
    std::sort(candidates.begin(), candidates.end());
    // First pass: cells whose 3x3 test alone shows they can move, so the
    // articulation search (the costly part) runs only when none can.
    for (const Candidate& c : candidates) {
      if (!is_start_[static_cast<std::size_t>(c.cell)] && locally_simple(owner(c.cell), c.cell)) {
        transfer(receiver, c.from, c.cell);
        return true;
      }
    }
    for (const Candidate& c : candidates) {
      if (movable(c.cell, receiver, allows)) {
        transfer(receiver, c.from, c.cell);
        return true;
      }
    }
    return false;
  }

  template <typename Allows>
  bool movable(int cell, int receiver, Allows allows) {
    const int donor = owner(cell);
    if (donor < 0 || donor == receiver || !allows(donor)) return false;
    if (is_start_[static_cast<std::size_t>(cell)]) return false;
    return stays_connected_without(donor, cell);
  }

  /// The receiver's cells; a list that also holds cells it has given away,
  /// which are dropped here, lazily. A cell given away and taken back before
  /// that is listed twice; the scan budget counts both, so the list keeps them.
  const std::vector<int>& live_cells(int r) {
    auto& list = cells_[static_cast<std::size_t>(r)];
    if (has_given_[static_cast<std::size_t>(r)]) {
      std::erase_if(list, [&](int i) { return owner(i) != r; });
      has_given_[static_cast<std::size_t>(r)] = false;
    }
    return list;
  }

  void transfer(int receiver, int from, int cell) {
    const int donor = owner(cell);
    count_pairs_around(cell, -1);
    owner_[static_cast<std::size_t>(cell)] = receiver;
    count_pairs_around(cell, 1);
    update_boundary_around(cell);
    cells_[static_cast<std::size_t>(receiver)].push_back(cell);
    cuts_valid_[static_cast<std::size_t>(receiver)] = false;
    cuts_valid_[static_cast<std::size_t>(donor)] = false;
    has_given_[static_cast<std::size_t>(donor)] = true;
    --sizes_[static_cast<std::size_t>(donor)];
    ++sizes_[static_cast<std::size_t>(receiver)];
    previous_[static_cast<std::size_t>(receiver)] = from;
    explore(receiver, cell);
    // The donor's exploration cell may just have left it.
    if (owner(explore_[static_cast<std::size_t>(donor)]) != donor) {
      explore(donor, problem_.start_index(donor));
      previous_[static_cast<std::size_t>(donor)] = -1;
    }
  }

  void explore(int r, int cell) {
    explore_[static_cast<std::size_t>(r)] = cell;
    explorers_.move(r, grid_.cell(cell));
  }

  /// Whether cell has a 4-neighbour in another sub-area.
  bool borders_other_area(int cell) const {
    const int r = owner(cell);
    if (r < 0) return false;
    std::array<int, 4> next{};
    const int n = neighbourhoods_.free_neighbours(cell, next);
    for (int k = 0; k < n; ++k) {
      const int b = owner(next[static_cast<std::size_t>(k)]);
      if (b >= 0 && b != r) return true;
    }
    return false;
  }

  void update_boundary(int cell) {
    on_boundary_[static_cast<std::size_t>(cell)] = borders_other_area(cell) ? 1 : 0;
  }

  /// A transfer changes whether cell and its 4-neighbours border another
  /// sub-area, and nothing else's.
  void update_boundary_around(int cell) {
    update_boundary(cell);
    std::array<int, 4> next{};
    const int n = neighbourhoods_.free_neighbours(cell, next);
    for (int k = 0; k < n; ++k) update_boundary(next[static_cast<std::size_t>(k)]);
  }

  /// Whether removing cell leaves the donor connected: it must not be an
  /// articulation point of the donor's cell graph. Articulation points are
  /// cached per sub-area and recomputed only after that sub-area changed.
  bool stays_connected_without(int donor, int cell) {
    if (locally_simple(donor, cell)) return true;
    if (!cuts_valid_[static_cast<std::size_t>(donor)]) find_articulation_points(donor);
    return is_cut_[static_cast<std::size_t>(cell)] == 0;
  }

  /// The cheap, common case: the donor's cells around `cell` form one arc
  /// of its 3x3 ring, so they stay connected to each other without it.
  bool locally_simple(int donor, int cell) const {
    return kRingStaysConnected[neighbourhoods_.ring_owned_by(cell, donor, owner_)];
  }

  /// Tarjan's low-link search, iterative so that long corridors cannot
  /// overflow the stack.
  void find_articulation_points(int donor) {
    cuts_valid_[static_cast<std::size_t>(donor)] = true;
    const std::vector<int>& cells = live_cells(donor);
    work_ += 4 * static_cast<long long>(cells.size());
    for (int i : cells) {
      is_cut_[static_cast<std::size_t>(i)] = 0;
      order_[static_cast<std::size_t>(i)] = -1;
    }
    const int root = problem_.start_index(donor);
    int clock = 0;
    int root_children = 0;
    order_[static_cast<std::size_t>(root)] = clock;
    dfs_stack_.assign(1, {root, -1, neighbourhoods_.free_mask(root), clock, clock});
    ++clock;
    std::vector<DfsFrame>& stack = dfs_stack_;
    while (!stack.empty()) {
      DfsFrame& f = stack.back();
      if (f.pending != 0) {
        const int j = f.cell + neighbourhoods_.step(static_cast<unsigned>(std::countr_zero(f.pending)));
        f.pending &= f.pending - 1;
        if (owner(j) != donor || j == f.parent) continue;
        auto& oj = order_[static_cast<std::size_t>(j)];
        if (oj < 0) {
          oj = clock;
          if (f.cell == root) ++root_children;
          stack.push_back({j, f.cell, neighbourhoods_.free_mask(j), clock, clock});
          ++clock;
        } else {
          f.low = std::min(f.low, oj);
        }
        continue;
      }
      const DfsFrame done = f;
      stack.pop_back();
      if (stack.empty()) break;
      DfsFrame& parent = stack.back();
      parent.low = std::min(parent.low, done.low);
      if (parent.cell != root && done.low >= parent.order) is_cut_[static_cast<std::size_t>(parent.cell)] = 1;
    }
    if (root_children > 1) is_cut_[static_cast<std::size_t>(root)] = 1;
  }

  const Problem& problem_;
  const Grid& grid_;
  Neighbourhoods neighbourhoods_;
  detail::EuclideanDistances distances_;
  /// explore_ as cells, with bounds that let most free-rule choices skip the
  /// reward's sums.
  detail::ExplorerCells explorers_;
  std::vector<int>& owner_;
  const Deadline& deadline_;
  std::vector<int> sizes_;
  std::vector<int> by_size_;  ///< the robots, smallest sub-area first (sort_by_size)
  std::vector<std::vector<int>> cells_;
  std::vector<bool> cuts_valid_;
  std::vector<bool> has_given_;  ///< gave a cell away since its list was last pruned
  /// Per sub-area, the sub-areas next to it, kept up to date by transfer().
  std::vector<std::vector<Neighbour>> neighbours_;
  std::vector<char> on_boundary_;  ///< per cell: borders another sub-area
  std::vector<char> is_cut_;
  std::vector<int> order_;
  std::vector<DfsFrame> dfs_stack_;
  std::vector<Candidate> near_start_;  ///< take_nearest_to_start's, kept so that a call allocates nothing
  std::vector<int> explore_;
  std::vector<int> previous_;
  std::vector<char> is_start_;
  double mean_ = 0.0;
  static constexpr long long kSkipMoves = 64;
  /// Cells scanned per free cell before redistribution stops: it keeps the
  /// stage linear in the map on maps where sub-areas lock each other in
  /// (thin, interleaved RPEP regions), where more scanning buys little.
  static constexpr long long kWorkPerCell = 2000;
  /// Counted in the scan units of the plain algorithm (each giver search 2,
  /// each nearest-to-start search 1 and each articulation search 4 per
  /// listed cell of the sub-area scanned), however little the caches above
  /// actually scan: where the budget runs out decides the partition on large
  /// maps, so it must not depend on how fast the scans are.
  long long work_ = 0;
  std::vector<long long> skip_until_;
  long long moves_ = 0;
};

}  // namespace

void redistribute(const Problem& problem, Partition& partition, const Deadline& deadline) {
  Redistribution(problem, partition, deadline).run();
}

}  // namespace gridsweep
