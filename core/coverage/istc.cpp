#include "core/coverage/istc.hpp"

#include <algorithm>
#include <deque>
#include <limits>

#include "core/coverage/spanning_tree.hpp"
#include "core/metrics.hpp"

namespace gridsweep {

namespace {

using detail::MegaCells;
using detail::TreeOrientation;

/// A path under construction: a singly linked list of cells, so that a
/// detour is spliced in at the cost of its own length.
struct PathList {
  std::vector<int> cell;
  std::vector<int> next;  ///< -1 at the tail
  int tail = -1;

  int push_after(int node, int c) {
    cell.push_back(c);
    next.push_back(node < 0 ? -1 : next[static_cast<std::size_t>(node)]);
    const int id = static_cast<int>(cell.size()) - 1;
    if (node >= 0) next[static_cast<std::size_t>(node)] = id;
    if (node == tail) tail = id;
    return id;
  }
  std::vector<int> cells() const {
    std::vector<int> out;
    out.reserve(cell.size());
    for (int n = cell.empty() ? -1 : 0; n >= 0; n = next[static_cast<std::size_t>(n)]) {
      out.push_back(cell[static_cast<std::size_t>(n)]);
    }
    return out;
  }
};

class Istc {
 public:
  Istc(const Grid& grid, const SubArea& area, const IstcParams& params, const Deadline& deadline)
      : grid_(grid),
        area_(area),
        params_(params),
        deadline_(deadline),
        in_area_(static_cast<std::size_t>(grid.size()), 0),
        successor_(static_cast<std::size_t>(grid.size()), -1),
        mark_(static_cast<std::size_t>(grid.size()), 0),
        dist_(static_cast<std::size_t>(grid.size()), -1),
        parent_(static_cast<std::size_t>(grid.size()), -1) {
    for (int i : area.cells) in_area_[static_cast<std::size_t>(i)] = 1;
    mega_ = detail::find_mega_cells(grid, in_area_);
  }

  CoveragePath run() {
    const std::vector<int> route = route_to_mega_cells();
    const std::vector<int> members = route.empty() ? std::vector<int>{} : component_at(route.back());
    std::vector<int> best;
    std::pair<std::size_t, int> best_cost{std::numeric_limits<std::size_t>::max(), 0};
    // Both tree orientations and both directions round the tree: the
    // cheapest (shortest, then fewest turns) wins (DESIGN.md decision 7).
    for (TreeOrientation orientation : {TreeOrientation::kRows, TreeOrientation::kColumns}) {
      for (bool reverse : {false, true}) {
        deadline_.check();
        std::vector<int> path = plan_variant(route, members, orientation, reverse);
        const std::pair<std::size_t, int> cost{path.size(), turns_of(path)};
        if (cost < best_cost) {
          best_cost = cost;
          best = std::move(path);
        }
        if (members.empty()) break;
      }
      if (members.empty()) break;
    }
    CoveragePath out;
    out.cells.reserve(best.size());
    for (int i : best) out.cells.push_back(grid_.cell(i));
    return out;
  }

 private:
  bool inside(int i) const { return in_area_[static_cast<std::size_t>(i)] != 0; }
  int mega_of(int i) const {
    const Cell c = grid_.cell(i);
    return mega_.at(c.row / 2, c.col / 2);
  }

  int turns_of(const std::vector<int>& path) const {
    CoveragePath p;
    for (int i : path) p.cells.push_back(grid_.cell(i));
    return count_turns(p);
  }

  /// A new stamp for mark_, so that per-search sets need no clearing.
  int fresh_mark() {
    if (++epoch_ == std::numeric_limits<int>::max()) {
      std::fill(mark_.begin(), mark_.end(), 0);
      epoch_ = 1;
    }
    return epoch_;
  }

  /// BFS from start inside the area to the first cell of a whole mega-cell:
  /// the cells from start up to and including that cell. Empty when the
  /// area holds no whole mega-cell.
  std::vector<int> route_to_mega_cells() {
    if (mega_.top_left.empty()) return {};
    const int seen = fresh_mark();
    std::deque<int> queue{area_.start};
    mark_[static_cast<std::size_t>(area_.start)] = seen;
    parent_[static_cast<std::size_t>(area_.start)] = -1;
    std::array<int, 4> next{};
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      if (mega_of(i) >= 0) {
        std::vector<int> route;
        for (int v = i; v >= 0; v = parent_[static_cast<std::size_t>(v)]) route.push_back(v);
        std::reverse(route.begin(), route.end());
        return route;
      }
      const int n = grid_.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (inside(j) && mark_[static_cast<std::size_t>(j)] != seen) {
          mark_[static_cast<std::size_t>(j)] = seen;
          parent_[static_cast<std::size_t>(j)] = i;
          queue.push_back(j);
        }
      }
    }
    return {};
  }

  /// The connected mega-cells around the mega-cell holding cell.
  std::vector<int> component_at(int cell) const {
    std::vector<char> seen(mega_.top_left.size(), 0);
    const int first = mega_of(cell);
    std::vector<int> members{first};
    seen[static_cast<std::size_t>(first)] = 1;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const Cell tl = grid_.cell(mega_.top_left[static_cast<std::size_t>(members[k])]);
      for (const Cell step : kSteps) {
        const int m = mega_.at(tl.row / 2 + step.row, tl.col / 2 + step.col);
        if (m >= 0 && seen[static_cast<std::size_t>(m)] == 0) {
          seen[static_cast<std::size_t>(m)] = 1;
          members.push_back(m);
        }
      }
    }
    return members;
  }

  std::vector<int> plan_variant(const std::vector<int>& route, const std::vector<int>& members,
                                TreeOrientation orientation, bool reverse) {
    PathList path;
    basic_path(route, members, orientation, reverse, path);
    add_supplemental_paths(path);
    return path.cells();
  }

  /// The route from the start (without its last cell) and then the whole
  /// cycle round the tree from where the route meets it.
  void basic_path(const std::vector<int>& route, const std::vector<int>& members, TreeOrientation orientation,
                  bool reverse, PathList& path) {
    int node = path.push_after(-1, area_.start);
    path.tail = node;
    if (members.empty()) return;
    for (std::size_t k = 1; k + 1 < route.size(); ++k) node = path.push_after(node, route[k]);
    const auto tree = detail::spanning_tree(grid_, mega_, members, orientation);
    detail::circumnavigate(grid_, mega_, members, tree, successor_);
    if (reverse) invert_cycle(members);
    const int entry = route.back();
    if (entry != area_.start) node = path.push_after(node, entry);
    for (int c = successor_[static_cast<std::size_t>(entry)]; c != entry;
         c = successor_[static_cast<std::size_t>(c)]) {
      node = path.push_after(node, c);
    }
  }

  void invert_cycle(const std::vector<int>& members) {
    std::vector<std::pair<int, int>> links;
    for (int m : members) {
      const int tl = mega_.top_left[static_cast<std::size_t>(m)];
      for (int i : {tl, tl + 1, tl + grid_.cols(), tl + grid_.cols() + 1}) {
        links.emplace_back(successor_[static_cast<std::size_t>(i)], i);
      }
    }
    for (const auto& [from, to] : links) successor_[static_cast<std::size_t>(from)] = to;
  }

  /// Connected groups of area cells the path does not visit, largest first.
  std::vector<std::vector<int>> missed_components(const PathList& path) {
    const int on_path = fresh_mark();
    for (int c : path.cell) mark_[static_cast<std::size_t>(c)] = on_path;
    std::vector<std::vector<int>> groups;
    std::array<int, 4> next{};
    for (int seed : area_.cells) {
      if (mark_[static_cast<std::size_t>(seed)] == on_path) continue;
      std::vector<int> group{seed};
      mark_[static_cast<std::size_t>(seed)] = on_path;
      for (std::size_t k = 0; k < group.size(); ++k) {
        const int n = grid_.free_neighbours(group[k], next);
        for (int m = 0; m < n; ++m) {
          const int j = next[static_cast<std::size_t>(m)];
          if (inside(j) && mark_[static_cast<std::size_t>(j)] != on_path) {
            mark_[static_cast<std::size_t>(j)] = on_path;
            group.push_back(j);
          }
        }
      }
      std::sort(group.begin(), group.end());
      groups.push_back(std::move(group));
    }
    std::stable_sort(groups.begin(), groups.end(),
                     [](const auto& a, const auto& b) { return a.size() > b.size(); });
    return groups;
  }

  /// Covers each missed group with the cheapest of up to N_s detours, each
  /// leaving the path at a node next to the group and rejoining it at the
  /// node after (or ending there when the node is the path's tail).
  void add_supplemental_paths(PathList& path) {
    // Every variant's basic path visits the same cells (the route and the
    // whole mega-cells, whichever tree joins them), so they miss the same
    // groups, found once.
    if (!groups_known_) {
      groups_ = missed_components(path);
      walks_.assign(groups_.size(), {});
      groups_known_ = true;
    }
    if (groups_.empty()) return;
    std::vector<int> node_of(static_cast<std::size_t>(grid_.size()), -1);
    for (std::size_t n = 0; n < path.cell.size(); ++n)
      node_of[static_cast<std::size_t>(path.cell[n])] = static_cast<int>(n);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::vector<int>& group = groups_[g];
      deadline_.check();
      const std::vector<int> attach = attach_nodes(group, path, node_of);
      std::vector<int> best_detour;
      int best_node = -1;
      for (int node : attach) {
        const int after = path.next[static_cast<std::size_t>(node)];
        std::vector<int> detour = cover_walk(g, path.cell[static_cast<std::size_t>(node)],
                                             after < 0 ? -1 : path.cell[static_cast<std::size_t>(after)]);
        if (best_node < 0 || detour.size() < best_detour.size()) {
          best_detour = std::move(detour);
          best_node = node;
        }
        if (best_detour.size() == group.size()) break;  // no detour can be shorter
      }
      int node = best_node;
      for (int c : best_detour) {
        node = path.push_after(node, c);
        node_of[static_cast<std::size_t>(c)] = node;
      }
    }
  }

  /// Path nodes next to the group: the tail first when it is one (a detour
  /// there needs no way back), then up to N_s others in cell order.
  std::vector<int> attach_nodes(const std::vector<int>& group, const PathList& path,
                                const std::vector<int>& node_of) {
    std::vector<int> nodes;
    const int taken = fresh_mark();
    std::array<int, 4> next{};
    for (int c : group) {
      const int n = grid_.free_neighbours(c, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        const int node = node_of[static_cast<std::size_t>(j)];
        if (node < 0 || mark_[static_cast<std::size_t>(j)] == taken) continue;
        mark_[static_cast<std::size_t>(j)] = taken;
        if (node == path.tail) {
          nodes.insert(nodes.begin(), node);
        } else {
          nodes.push_back(node);
        }
      }
    }
    const auto limit = static_cast<std::size_t>(std::max(1, params_.supplemental_paths)) +
                       ((!nodes.empty() && nodes.front() == path.tail) ? 1U : 0U);
    if (nodes.size() > limit) nodes.resize(limit);
    return nodes;
  }

  /// A walk that enters group g from `from`, visits all of it, and ends
  /// next to `rejoin` (a cell of the path after `from`), or anywhere when
  /// rejoin is -1: greedy_walk's, then the shortest way back.
  std::vector<int> cover_walk(std::size_t g, int from, int rejoin) {
    std::vector<int> walk = greedy_walk(g, from);
    const int current = walk.back();
    if (rejoin >= 0 && !adjacent(current, rejoin)) {
      // Every group cell is visited by now, so the way back may use them all.
      const int member = fresh_mark();
      for (int c : groups_[g]) mark_[static_cast<std::size_t>(c)] = member;
      auto in_group = [&](int c) { return mark_[static_cast<std::size_t>(c)] == member; };
      const std::vector<int> back =
          shortest_walk(current, from, in_group, [&](int c) { return c == from || adjacent(c, rejoin); });
      walk.insert(walk.end(), back.begin(), back.end());
    }
    return walk;
  }

  /// A walk from `from` through all of group g. It depends on the group and
  /// `from` alone, and the variants try many of the same attach cells, so
  /// each walk is made once and kept.
  std::vector<int> greedy_walk(std::size_t g, int from) {
    auto& known = walks_[g];
    for (const auto& [start, walk] : known) {
      if (start == from) return walk;
    }
    known.emplace_back(from, visit_all(groups_[g], from));
    return known.back().second;
  }

  /// Moves prefer the unvisited neighbour with the fewest unvisited
  /// neighbours (Warnsdorff's rule), then going straight, which finds a
  /// Hamiltonian walk through most corridor and strip shapes.
  std::vector<int> visit_all(const std::vector<int>& group, int from) {
    // mark_ holds `member` for unvisited group cells and `member + 1` for
    // visited ones, so membership and visits cost one lookup each.
    const int member = fresh_mark();
    const int visited_mark = fresh_mark();
    for (int c : group) mark_[static_cast<std::size_t>(c)] = member;
    auto in_group = [&](int c) {
      const int m = mark_[static_cast<std::size_t>(c)];
      return m == member || m == visited_mark;
    };
    auto unvisited = [&](int c) { return mark_[static_cast<std::size_t>(c)] == member; };
    auto visit = [&](int c) { mark_[static_cast<std::size_t>(c)] = visited_mark; };
    auto degree = [&](int c) {
      std::array<int, 4> next{};
      const int n = grid_.free_neighbours(c, next);
      int d = 0;
      for (int k = 0; k < n; ++k) d += unvisited(next[static_cast<std::size_t>(k)]) ? 1 : 0;
      return d;
    };
    std::vector<int> walk;
    std::size_t left = group.size();
    int current = from;
    int previous = -1;
    while (left > 0) {
      int best = -1;
      int best_degree = 5;
      bool best_straight = false;
      std::array<int, 4> next{};
      const int n = grid_.free_neighbours(current, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (!unvisited(j)) continue;
        const int d = degree(j);
        const bool straight = previous >= 0 && j - current == current - previous;
        if (d < best_degree || (d == best_degree && straight && !best_straight)) {
          best = j;
          best_degree = d;
          best_straight = straight;
        }
      }
      if (best >= 0) {
        walk.push_back(best);
        visit(best);
        --left;
        previous = current;
        current = best;
        continue;
      }
      // Stuck: walk (through visited group cells) to the nearest unvisited one.
      const std::vector<int> hop = shortest_walk(current, from, in_group, unvisited);
      for (int c : hop) walk.push_back(c);
      visit(hop.back());
      --left;
      previous = hop.size() >= 2 ? hop[hop.size() - 2] : current;
      current = hop.back();
    }
    return walk;
  }

  bool adjacent(int a, int b) const {
    const Cell x = grid_.cell(a);
    const Cell y = grid_.cell(b);
    return std::abs(x.row - y.row) + std::abs(x.col - y.col) == 1;
  }

  /// Shortest walk from `source` through group cells (and `from`) to the
  /// nearest cell that satisfies goal: the cells after source, goal last.
  template <typename InGroup, typename Goal>
  std::vector<int> shortest_walk(int source, int from, InGroup in_group, Goal goal) {
    const int seen = fresh_search();
    queue_.assign(1, source);
    dist_[static_cast<std::size_t>(source)] = seen;
    parent_[static_cast<std::size_t>(source)] = -1;
    std::array<int, 4> next{};
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int i = queue_[head];
      if (i != source && goal(i)) {
        std::vector<int> walk;
        for (int v = i; v != source; v = parent_[static_cast<std::size_t>(v)]) walk.push_back(v);
        std::reverse(walk.begin(), walk.end());
        return walk;
      }
      const int n = grid_.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if ((in_group(j) || j == from) && dist_[static_cast<std::size_t>(j)] != seen) {
          dist_[static_cast<std::size_t>(j)] = seen;
          parent_[static_cast<std::size_t>(j)] = i;
          queue_.push_back(j);
        }
      }
    }
    throw std::logic_error("ISTC: a missed group is not connected to its attach cell");
  }

  int fresh_search() { return ++search_epoch_; }

  const Grid& grid_;
  const SubArea& area_;
  IstcParams params_;
  const Deadline& deadline_;
  std::vector<char> in_area_;
  MegaCells mega_;
  std::vector<int> successor_;
  std::vector<int> mark_;
  int epoch_ = 0;
  std::vector<int> dist_;  ///< search stamps of shortest_walk
  int search_epoch_ = 0;
  std::vector<int> parent_;
  std::vector<int> queue_;  ///< shortest_walk's queue, kept so that each search reuses its memory
  bool groups_known_ = false;
  std::vector<std::vector<int>> groups_;  ///< missed_components of the basic paths
  /// Per group, the greedy walks made so far: (from, walk).
  std::vector<std::vector<std::pair<int, std::vector<int>>>> walks_;
};

/// A sub-area copied into a grid of its own: its bounding box, widened to
/// start on an even row and column so that the 2x2 mega-cells fall where
/// they fall on the whole map, with every cell outside the area blocked.
/// ISTC then keeps its per-cell state for the box, not the map, per robot.
/// Within a rectangle, index order is the map's row-major order, and every
/// cell ISTC looks at is an area cell, so each of its tie-breaks (and so
/// the path) is the one it makes on the whole map.
struct CutOut {
  Grid grid;
  Cell origin;  ///< the map cell at the cut-out's [0, 0]
  SubArea area;

  Cell to_map(Cell local) const { return {local.row + origin.row, local.col + origin.col}; }
};

CutOut cut_out(const Grid& grid, const SubArea& area) {
  Cell low = grid.cell(area.start);
  Cell high = low;
  for (int i : area.cells) {
    const Cell c = grid.cell(i);
    low = {std::min(low.row, c.row), std::min(low.col, c.col)};
    high = {std::max(high.row, c.row), std::max(high.col, c.col)};
  }
  const Cell origin{low.row - low.row % 2, low.col - low.col % 2};
  const int rows = high.row - origin.row + 1;
  const int cols = high.col - origin.col + 1;
  auto local = [&](int i) {
    const Cell c = grid.cell(i);
    return (c.row - origin.row) * cols + (c.col - origin.col);
  };
  std::vector<bool> blocked(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), true);
  SubArea inside{{}, local(area.start)};
  inside.cells.reserve(area.cells.size());
  for (int i : area.cells) {
    inside.cells.push_back(local(i));
    blocked[static_cast<std::size_t>(inside.cells.back())] = false;
  }
  return CutOut{Grid(rows, cols, std::move(blocked)), origin, std::move(inside)};
}

}  // namespace

CoveragePath plan_istc(const Grid& grid, const SubArea& area, const IstcParams& params,
                       const Deadline& deadline) {
  if (area.cells.empty()) throw std::invalid_argument("ISTC needs a non-empty sub-area");
  const CutOut cut = cut_out(grid, area);
  CoveragePath path = Istc(cut.grid, cut.area, params, deadline).run();
  for (Cell& c : path.cells) c = cut.to_map(c);
  return path;
}

}  // namespace gridsweep
