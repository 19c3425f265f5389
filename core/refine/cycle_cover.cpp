#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <queue>

#include "core/refine/local_area.hpp"

namespace gridsweep::refine_detail {

namespace {

class CycleCover {
 public:
  CycleCover(const LocalArea& area, bool rows_first, bool augment)
      : area_(area),
        grid_(area.grid),
        rows_first_(rows_first),
        augment_(augment),
        succ_(static_cast<std::size_t>(grid_.size()), -1),
        pred_(static_cast<std::size_t>(grid_.size()), -1),
        root_(static_cast<std::size_t>(grid_.size()), -1) {
    survey();
  }

  /// The walk round the start's cycle one way, then the other.
  std::array<std::vector<int>, 2> run() {
    make_blocks();
    match_dominoes();
    merge_all();
    // The walks look up every neighbour's cycle: one step each from here on.
    for (int c : area_.cells) root_[at(c)] = find(c);
    std::array<std::vector<int>, 2> walks;
    for (std::size_t way = 0; way < 2; ++way) {
      if (way == 1) reverse(find(area_.start));
      walks[way].reserve(area_.cells.size() * 2);
      done_.assign(static_cast<std::size_t>(grid_.size()), 0);
      done_[static_cast<std::size_t>(find(area_.start))] = 1;
      emit(area_.start, walks[way]);
    }
    return walks;
  }

 private:
  std::size_t at(int i) const { return static_cast<std::size_t>(i); }

  /// Every 2x2 window is looked at for blocks and for each join it could
  /// make, several times a run: whether its four cells are all in the
  /// area is worked out once. Its top-left cell has its right and lower
  /// neighbours in the area, and the cell to the right its lower one.
  void survey() {
    whole_window_.assign(static_cast<std::size_t>(grid_.size()), 0);
    for (int w = 0; w + 1 < grid_.size(); ++w) {
      whole_window_[at(w)] = static_cast<char>(grid_.is_free(w) && (grid_.free_mask(w) & 6U) == 6U &&
                                               (grid_.free_mask(w + 1) & 4U) != 0);
    }
  }

  int find(int c) {
    while (root_[at(c)] != c) c = root_[at(c)] = root_[at(root_[at(c)])];
    return c;
  }

  void new_cycle(std::initializer_list<int> ring) {
    const int first = *ring.begin();
    const int* prev = nullptr;
    for (const int& c : ring) {
      if (prev != nullptr) link(*prev, c);
      root_[at(c)] = first;
      prev = &c;
    }
    link(*prev, first);
    size_[at(first)] = static_cast<int>(ring.size());
  }

  /// Every aligned 2x2 block inside the area is a clockwise 4-cycle.
  void make_blocks() {
    size_.assign(static_cast<std::size_t>(grid_.size()), 0);
    const int cols = grid_.cols();
    for (int r = 0; r + 1 < grid_.rows(); r += 2) {
      for (int c = 0; c + 1 < cols; c += 2) {
        const int tl = r * cols + c;
        if (whole_window_[at(tl)] != 0) new_cycle({tl, tl + 1, tl + 1 + cols, tl + cols});
      }
    }
  }

  int free_loose_neighbours(int c) const {
    std::array<int, 4> next{};
    const int n = grid_.free_neighbours(c, next);
    int d = 0;
    for (int k = 0; k < n; ++k) d += succ_[at(next[static_cast<std::size_t>(k)])] < 0 ? 1 : 0;
    return d;
  }

  /// The cells no block holds are paired into dominoes, each with the
  /// loose neighbour that has the fewest loose neighbours itself, then
  /// augmenting paths pair up what that left single (the grid graph is
  /// bipartite, so this is a maximum matching's step) when asked: more
  /// dominoes, though not always ones that join; a cell still single
  /// is a cycle of one.
  void match_dominoes() {
    std::vector<int> loose;
    for (int c : area_.cells) {
      if (succ_[at(c)] < 0) loose.push_back(c);
    }
    mate_.assign(static_cast<std::size_t>(grid_.size()), -1);
    std::vector<int> degree(loose.size());
    for (std::size_t k = 0; k < loose.size(); ++k) degree[k] = free_loose_neighbours(loose[k]);
    std::vector<std::size_t> order(loose.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return degree[a] < degree[b]; });
    for (std::size_t k : order) {
      const int x = loose[k];
      if (mate_[at(x)] >= 0) continue;
      std::array<int, 4> next{};
      const int n = grid_.free_neighbours(x, next);
      int best = -1;
      int best_degree = 5;
      for (int m = 0; m < n; ++m) {
        const int y = next[static_cast<std::size_t>(m)];
        if (succ_[at(y)] >= 0 || mate_[at(y)] >= 0) continue;
        const int d = free_loose_neighbours(y);
        if (d < best_degree) {
          best = y;
          best_degree = d;
        }
      }
      if (best >= 0) {
        mate_[at(x)] = best;
        mate_[at(best)] = x;
      }
    }
    if (augment_) {
      for (int x : loose) {
        if (mate_[at(x)] < 0) augment_from(x, loose.size());
      }
    }
    for (int x : loose) {
      const int y = mate_[at(x)];
      if (y < 0) {
        new_cycle({x});
      } else if (x < y) {
        new_cycle({x, y});
      }
    }
  }

  /// Breadth-first search for an alternating path from the single cell x
  /// to another single cell; flips it when found.
  void augment_from(int x, std::size_t limit) {
    std::vector<int> parent_of;  // parent_of[k] pairs with queue[k]
    std::vector<int> queue{x};
    parent_of.push_back(-1);
    ++search_epoch_;
    seen_.resize(static_cast<std::size_t>(grid_.size()), 0);
    seen_[at(x)] = search_epoch_;
    std::array<int, 4> next{};
    for (std::size_t h = 0; h < queue.size() && queue.size() <= 2 * limit; ++h) {
      const int u = queue[h];  // a cell reached by a matched edge (or x)
      const int n = grid_.free_neighbours(u, next);
      for (int m = 0; m < n; ++m) {
        const int y = next[static_cast<std::size_t>(m)];
        if (succ_[at(y)] >= 0 || seen_[at(y)] == search_epoch_ || y == mate_[at(u)]) continue;
        seen_[at(y)] = search_epoch_;
        if (mate_[at(y)] < 0) {
          // Flip: y pairs with u, u's old mate with the cell before it, ...
          int cell = y;
          for (std::size_t k = h;; k = static_cast<std::size_t>(parent_of[k])) {
            const int from = queue[k];
            const int old = mate_[at(from)];
            mate_[at(from)] = cell;
            mate_[at(cell)] = from;
            if (parent_of[k] < 0) break;
            cell = old;
          }
          return;
        }
        const int w = mate_[at(y)];
        if (seen_[at(w)] == search_epoch_) continue;
        seen_[at(w)] = search_epoch_;
        queue.push_back(w);
        parent_of.push_back(static_cast<int>(h));
      }
    }
  }

  void link(int from, int to) {
    succ_[at(from)] = to;
    pred_[at(to)] = from;
  }

  /// Turns a cycle round, walking it once (after the swap at x, the cell
  /// that followed x is its predecessor).
  void reverse(int root) {
    int x = root;
    do {
      std::swap(succ_[at(x)], pred_[at(x)]);
      x = pred_[at(x)];
    } while (x != root);
  }

  bool has_edge(int from, int to) const { return succ_[at(from)] == to; }

  /// Joins the cycles through edge u-v and edge x-y of the unit square
  /// u v y x (u next to x, v next to y), if they are different cycles.
  bool try_join(int u, int v, int x, int y) {
    if (!(has_edge(u, v) || has_edge(v, u)) || !(has_edge(x, y) || has_edge(y, x))) return false;
    int a = find(u);
    int b = find(x);
    if (a == b) return false;
    // Joining needs the two edges to run opposite ways: u->v with y->x, or
    // v->u with x->y. Turn the smaller cycle round when they do not.
    const bool opposite = (has_edge(u, v) && has_edge(y, x)) || (has_edge(v, u) && has_edge(x, y));
    if (!opposite) reverse(size_[at(a)] < size_[at(b)] ? a : b);
    if (has_edge(u, v) && has_edge(y, x)) {
      link(u, x);
      link(y, v);
    } else {
      link(v, y);
      link(x, u);
    }
    if (size_[at(a)] < size_[at(b)]) std::swap(a, b);
    size_[at(a)] += size_[at(b)];
    root_[at(b)] = a;
    return true;
  }

  // ---- joining, fewest turns first ----------------------------------------
  //
  // Every join of two cycles costs the same length, but not the same turns:
  // two strips joined at their ends lose as many corners as they gain, joined
  // in the middle they gain four. So joins are made cheapest first (a greedy
  // spanning tree over the cycles, weighted by the turns a join adds), each
  // weight checked again when it is taken, since earlier joins change it.

  bool edge_between(int a, int b) const { return has_edge(a, b) || has_edge(b, a); }
  int other_neighbour(int c, int not_this) const {
    return succ_[at(c)] == not_this ? pred_[at(c)] : succ_[at(c)];
  }

  /// The four cells of a join: edge u-v of one cycle faces edge x-y of
  /// another (u next to x, v next to y). Side by side joins across
  /// vertical edges, which makes runs along rows.
  struct Join {
    int u, v, x, y;
  };
  Join join_at(int window, bool side_by_side) const {
    const int cols = grid_.cols();
    return side_by_side ? Join{window, window + cols, window + 1, window + 1 + cols}
                        : Join{window, window + 1, window + cols, window + cols + 1};
  }
  bool window_inside(int window) const { return whole_window_[at(window)] != 0; }
  bool joinable(const Join& j) {
    return edge_between(j.u, j.v) && edge_between(j.x, j.y) && find(j.u) != find(j.x);
  }
  /// Turns the join adds (negative when it removes corners).
  int turn_delta(const Join& j) const {
    const int au = other_neighbour(j.u, j.v);
    const int av = other_neighbour(j.v, j.u);
    const int bx = other_neighbour(j.x, j.y);
    const int by = other_neighbour(j.y, j.x);
    const int before =
        turn_at(au, j.u, j.v) + turn_at(j.u, j.v, av) + turn_at(bx, j.x, j.y) + turn_at(j.x, j.y, by);
    const int after =
        turn_at(au, j.u, j.x) + turn_at(j.u, j.x, bx) + turn_at(av, j.v, j.y) + turn_at(j.v, j.y, by);
    return after - before;
  }

  // (turns added, 1 when against the preferred direction, window, side by
  // side), packed into one word whose order is that of the tuple, as the
  // queue's comparisons are much of a run's work. Turns added lie in -8..8.
  struct Candidate {
    int delta;
    int rank;
    int window;
    bool side_by_side;
  };
  static std::uint64_t pack(const Candidate& c) {
    return (static_cast<std::uint64_t>(c.delta + 16) << 40U) | (static_cast<std::uint64_t>(c.rank) << 39U) |
           (static_cast<std::uint64_t>(c.window) << 1U) | (c.side_by_side ? 1U : 0U);
  }
  static Candidate unpack(std::uint64_t key) {
    return {static_cast<int>(key >> 40U) - 16, static_cast<int>((key >> 39U) & 1U),
            static_cast<int>((key >> 1U) & ((std::uint64_t{1} << 38U) - 1)), (key & 1U) != 0};
  }
  using Queue = std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>>;

  /// False when the window makes no join now.
  bool candidate(int window, bool side_by_side, std::uint64_t& key) {
    if (window < 0 || window >= grid_.size() || !window_inside(window)) return false;
    const Join j = join_at(window, side_by_side);
    if (!joinable(j)) return false;
    key = pack({turn_delta(j), side_by_side == rows_first_ ? 0 : 1, window, side_by_side});
    return true;
  }

  void offer(Queue& queue, int window, bool side_by_side) {
    std::uint64_t key = 0;
    if (candidate(window, side_by_side, key)) queue.push(key);
  }

  /// The windows that hold edge a-b, which a join has just made.
  void offer_around(Queue& queue, int a, int b) {
    const int cols = grid_.cols();
    const int low = std::min(a, b);
    const bool horizontal = std::max(a, b) - low == 1;
    for (int window : {low, horizontal ? low - cols : low - 1}) {
      if (window < 0) continue;
      if (horizontal && grid_.cell(window).col != grid_.cell(low).col) continue;
      if (!horizontal && grid_.cell(window).row != grid_.cell(low).row) continue;
      offer(queue, window, true);
      offer(queue, window, false);
    }
  }

  void merge_all() {
    // Heaped at once rather than pushed one by one; equal keys are the same
    // candidate, so the order they come out in is the same either way.
    std::vector<std::uint64_t> initial;
    std::uint64_t key = 0;
    for (int window = 0; window < grid_.size(); ++window) {
      if (candidate(window, true, key)) initial.push_back(key);
      if (candidate(window, false, key)) initial.push_back(key);
    }
    Queue queue(std::greater<>{}, std::move(initial));
    while (!queue.empty()) {
      const auto [delta, rank, window, side_by_side] = unpack(queue.top());
      queue.pop();
      const Join j = join_at(window, side_by_side);
      if (!joinable(j)) continue;
      const int now = turn_delta(j);
      if (now > delta) {
        queue.push(pack({now, rank, window, side_by_side}));
        continue;
      }
      try_join(j.u, j.v, j.x, j.y);
      offer_around(queue, j.u, j.x);
      offer_around(queue, j.v, j.y);
    }
  }

  /// The cycle from entry round to it, stepping out to every cycle not yet
  /// walked that borders it, walking that one, and stepping back. An
  /// explicit stack instead of recursion: a large area chains thousands of
  /// cycles, deeper than a worker thread's stack.
  struct EmitFrame {
    int entry = 0;  ///< where this cycle's walk began and ends
    int x = 0;      ///< the cell of the cycle being walked
    int k = 0;      ///< next neighbour of x to look at
    int n = 0;
    std::array<int, 4> next{};
    int child = -1;  ///< the neighbour whose cycle is being walked, -1 for none
  };

  void visit(EmitFrame& f, int cell, std::vector<int>& walk) {
    f.x = cell;
    f.k = 0;
    f.n = grid_.free_neighbours(cell, f.next);
    walk.push_back(cell);
  }

  void emit(int entry, std::vector<int>& walk) {
    std::vector<EmitFrame> stack(1);
    stack.back().entry = entry;
    visit(stack.back(), entry, walk);
    while (!stack.empty()) {
      EmitFrame& f = stack.back();
      if (f.child >= 0) {
        const int y = f.child;
        f.child = -1;
        if (walk.back() != y) walk.push_back(y);  // the walk round ends next to y
        walk.push_back(f.x);
      }
      int descend = -1;
      while (f.k < f.n) {
        const int y = f.next[static_cast<std::size_t>(f.k++)];
        const int root = root_[at(y)];  // flattened once the joins were done
        if (done_[at(root)] != 0) continue;
        done_[at(root)] = 1;
        descend = y;
        break;
      }
      if (descend >= 0) {
        f.child = descend;
        EmitFrame child;
        child.entry = descend;
        visit(child, descend, walk);
        stack.push_back(child);
        continue;
      }
      const int following = succ_[at(f.x)];
      if (following != f.entry) {
        visit(f, following, walk);
      } else {
        stack.pop_back();
      }
    }
  }

  const LocalArea& area_;
  const Grid& grid_;
  bool rows_first_;
  bool augment_;           ///< pair single cells by augmenting paths too
  std::vector<int> succ_;  ///< next cell on its cycle, -1 while on none
  std::vector<int> pred_;  ///< previous cell on its cycle
  std::vector<int> root_;  ///< union-find parent of each cell's cycle
  std::vector<int> size_;  ///< cells of each cycle, at its root
  std::vector<char> done_;
  std::vector<int> mate_;  ///< domino partner of each loose cell, -1 when single
  std::vector<int> seen_;
  std::vector<char> whole_window_;  ///< per window (its top-left cell), all four cells in the area
  int search_epoch_ = 0;
};

}  // namespace

std::array<std::vector<int>, 2> cycle_cover_walks(const LocalArea& area, bool rows_first, bool augment) {
  return CycleCover(area, rows_first, augment).run();
}

}  // namespace gridsweep::refine_detail
