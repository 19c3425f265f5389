#include "core/lanes/tour.hpp"

#include <algorithm>
#include <limits>

#include "core/metrics.hpp"

namespace gridsweep::lanes {

namespace {

/// Searches restricted to the area's cells, each stopping at its goal.
class AreaSearch {
 public:
  AreaSearch(const Grid& grid, const std::vector<int>& cells)
      : grid_(grid),
        in_(static_cast<std::size_t>(grid.size()), false),
        seen_(static_cast<std::size_t>(grid.size()), 0),
        distance_(static_cast<std::size_t>(grid.size()), 0) {
    for (const int i : cells) in_[static_cast<std::size_t>(i)] = true;
  }

  /// The first cell reached from `from` (in order of distance) for which
  /// `goal` holds; -1 when none.
  template <typename Goal>
  int nearest(int from, Goal goal) {
    begin(from);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int at = queue_[head];
      if (goal(at)) return at;
      expand(at);
    }
    return -1;
  }

  /// A shortest way from `from` to `to` (both in the area), excluding
  /// `from`, that keeps `heading` (a kSteps index, -1 for none) as long as
  /// it can and then goes straight as long as it can.
  std::vector<int> way(int from, int to, int heading) {
    begin(to);
    for (std::size_t head = 0; head < queue_.size() && !reached(from); ++head) expand(queue_[head]);
    std::vector<int> out;
    int at = from;
    while (at != to) {
      int best = -1;
      int best_k = -1;
      for (int k = 0; k < 4; ++k) {
        const int next = step(at, k);
        if (next < 0 || !reached(next) || dist(next) != dist(at) - 1) continue;
        if (best < 0 || k == heading) {
          best = next;
          best_k = k;
        }
      }
      out.push_back(best);
      heading = best_k;
      at = best;
    }
    return out;
  }

 private:
  void begin(int source) {
    ++stamp_;
    queue_.clear();
    mark(source, 0);
  }
  void mark(int cell, int d) {
    seen_[static_cast<std::size_t>(cell)] = stamp_;
    distance_[static_cast<std::size_t>(cell)] = d;
    queue_.push_back(cell);
  }
  bool reached(int cell) const { return seen_[static_cast<std::size_t>(cell)] == stamp_; }
  int dist(int cell) const { return distance_[static_cast<std::size_t>(cell)]; }
  int step(int cell, int k) const {
    if ((grid_.free_mask(cell) & (1U << static_cast<unsigned>(k))) == 0) return -1;
    const Cell c = grid_.cell(cell);
    const Cell s = kSteps[static_cast<std::size_t>(k)];
    const int next = grid_.index({c.row + s.row, c.col + s.col});
    return in_[static_cast<std::size_t>(next)] ? next : -1;
  }
  void expand(int at) {
    for (int k = 0; k < 4; ++k) {
      const int next = step(at, k);
      if (next >= 0 && !reached(next)) mark(next, dist(at) + 1);
    }
  }

  const Grid& grid_;
  std::vector<bool> in_;
  std::vector<unsigned> seen_;
  std::vector<int> distance_;
  std::vector<int> queue_;
  unsigned stamp_ = 0;
};

/// The kSteps index of the step from a to b (4-adjacent).
int heading_of(const Grid& grid, int a, int b) {
  const Cell ca = grid.cell(a);
  const Cell cb = grid.cell(b);
  for (int k = 0; k < 4; ++k) {
    const Cell s = kSteps[static_cast<std::size_t>(k)];
    if (ca.row + s.row == cb.row && ca.col + s.col == cb.col) return k;
  }
  return -1;
}

/// Sub-areas up to this many cells try several first lanes.
constexpr std::size_t kTriedUpTo = 2048;

class Tour {
 public:
  explicit Tour(const TourArea& area) : area_(area), search_(area.grid, area.cells) {
    const Grid& grid = area.grid;
    lane_at_.assign(static_cast<std::size_t>(grid.size()), -1);
    std::vector<std::vector<int>> by_region(area.decomposition.regions.size());
    for (const int i : area.cells) {
      const int region = area.decomposition.region_of[static_cast<std::size_t>(i)];
      if (region >= 0) by_region[static_cast<std::size_t>(region)].push_back(i);
    }
    for (std::size_t region = 0; region < by_region.size(); ++region) {
      if (by_region[region].empty()) continue;
      for (const Lane& lane : runs_of(grid, by_region[region], area.decomposition.regions[region].axis)) {
        lanes_.push_back(lane);
        for (int k = 0; k < lane.length; ++k) {
          lane_at_[static_cast<std::size_t>(grid.index(lane.at(k)))] = static_cast<int>(lanes_.size()) - 1;
        }
      }
    }
  }

  /// Ends of lanes the tour may begin with: the nearest, and both ends of
  /// the first and last lanes across the start's region.
  std::vector<int> first_targets() {
    const Grid& grid = area_.grid;
    std::vector<int> out;
    done_.assign(lanes_.size(), false);
    const int nearest = search_.nearest(area_.start, [&](int c) { return is_end(c); });
    if (nearest >= 0) out.push_back(nearest);
    // Each try is a whole tour; large sub-areas get the nearest end alone.
    if (area_.cells.size() > kTriedUpTo) return out;
    const int region = area_.decomposition.region_of[static_cast<std::size_t>(area_.start)];
    int low = -1;
    int high = -1;
    for (std::size_t l = 0; l < lanes_.size(); ++l) {
      const int r = area_.decomposition.region_of[static_cast<std::size_t>(grid.index(lanes_[l].first))];
      if (r != region) continue;
      if (low < 0 || lanes_[l].across() < lanes_[static_cast<std::size_t>(low)].across())
        low = static_cast<int>(l);
      if (high < 0 || lanes_[l].across() > lanes_[static_cast<std::size_t>(high)].across())
        high = static_cast<int>(l);
    }
    for (const int l : {low, high}) {
      if (l < 0) continue;
      out.push_back(grid.index(lanes_[static_cast<std::size_t>(l)].first));
      out.push_back(grid.index(lanes_[static_cast<std::size_t>(l)].last()));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// The tour whose first lane is entered at `first`.
  std::vector<int> from(int first) {
    done_.assign(lanes_.size(), false);
    left_.assign(lanes_.size(), 0);
    for (std::size_t l = 0; l < lanes_.size(); ++l) left_[l] = lanes_[l].length;
    visited_.assign(static_cast<std::size_t>(area_.grid.size()), false);
    path_ = {area_.start};
    visit(area_.start);
    int target = first;
    while (target >= 0) {
      go_to(target);
      sweep_lane_from(target);
      target = search_.nearest(path_.back(), [&](int c) { return is_end(c); });
    }
    return path_;
  }

 private:
  bool is_end(int cell) const {
    const int l = lane_at_[static_cast<std::size_t>(cell)];
    if (l < 0 || done_[static_cast<std::size_t>(l)]) return false;
    const Lane& lane = lanes_[static_cast<std::size_t>(l)];
    return cell == area_.grid.index(lane.first) || cell == area_.grid.index(lane.last());
  }

  void visit(int cell) {
    if (visited_[static_cast<std::size_t>(cell)]) return;
    visited_[static_cast<std::size_t>(cell)] = true;
    const int l = lane_at_[static_cast<std::size_t>(cell)];
    if (l >= 0 && --left_[static_cast<std::size_t>(l)] == 0) done_[static_cast<std::size_t>(l)] = true;
  }

  int heading() const {
    if (path_.size() < 2) return -1;
    return heading_of(area_.grid, path_[path_.size() - 2], path_.back());
  }

  void go_to(int target) {
    for (const int c : search_.way(path_.back(), target, heading())) {
      path_.push_back(c);
      visit(c);
    }
  }

  /// Sweeps the lane of `end` (one of its ends, where the path is) to its other end.
  void sweep_lane_from(int end) {
    const Grid& grid = area_.grid;
    const int l = lane_at_[static_cast<std::size_t>(end)];
    const Lane& lane = lanes_[static_cast<std::size_t>(l)];
    const bool forward = end == grid.index(lane.first);
    for (int k = 1; k < lane.length; ++k) {
      const int c = grid.index(lane.at(forward ? k : lane.length - 1 - k));
      path_.push_back(c);
      visit(c);
    }
    done_[static_cast<std::size_t>(l)] = true;
  }

  const TourArea& area_;
  AreaSearch search_;
  std::vector<Lane> lanes_;
  std::vector<int> lane_at_;
  std::vector<bool> done_;
  std::vector<int> left_;  ///< per lane, its cells not visited yet
  std::vector<bool> visited_;
  std::vector<int> path_;
};

}  // namespace

CoveragePath lane_tour(const TourArea& area) {
  Tour tour(area);
  CoveragePath best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const int first : tour.first_targets()) {
    CoveragePath path;
    for (const int c : tour.from(first)) path.cells.push_back(area.grid.cell(c));
    const double cost = static_cast<double>(path.cells.size()) + area.turn_cost * count_turns(path);
    if (cost < best_cost) {
      best_cost = cost;
      best = std::move(path);
    }
  }
  if (best.cells.empty()) best.cells.push_back(area.grid.cell(area.start));
  return best;
}

}  // namespace gridsweep::lanes
