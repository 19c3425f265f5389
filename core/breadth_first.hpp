#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/grid.hpp"

namespace gridsweep {

/// Breadth-first search over the free 4-neighbours of a grid. Each cell's
/// neighbours are looked at in kSteps order and sources are queued in the
/// order given, so the order cells are reached in is the same tie-break on
/// every run. One object can run many searches; each search resets only
/// the cells the previous one reached.
class BreadthFirst {
 public:
  static constexpr int kUnreached = -1;

  explicit BreadthFirst(const Grid& grid)
      : grid_(&grid), distance_(static_cast<std::size_t>(grid.size()), kUnreached) {
    order_.reserve(static_cast<std::size_t>(grid.free_count()));
  }

  /// Searches from `sources` (free cells; one listed twice is reached
  /// once). `enter(from, to)` is called once for each free neighbour `to`
  /// of a reached cell `from` that is not reached yet, and the search goes
  /// there only when it returns true; it may record what `to` inherits
  /// from `from` (a region, a parent). Returns the cells reached, in the
  /// order reached, which is also the order of their distances.
  template <typename Enter>
  const std::vector<int>& search(std::span<const int> sources, Enter enter) {
    reset();
    for (const int source : sources) {
      if (!reached(source)) reach(source, 0);
    }
    std::array<int, 4> next{};
    for (std::size_t head = 0; head < order_.size(); ++head) {
      const int from = order_[head];
      const int steps = distance(from) + 1;
      const int count = grid_->free_neighbours(from, next);
      for (int k = 0; k < count; ++k) {
        const int to = next[static_cast<std::size_t>(k)];
        if (!reached(to) && enter(from, to)) reach(to, steps);
      }
    }
    return order_;
  }

  /// Every free cell connected to a source.
  const std::vector<int>& search(std::span<const int> sources) {
    return search(sources, [](int, int) { return true; });
  }

  /// Steps from the nearest source in the last search; kUnreached where it
  /// did not go.
  int distance(int cell) const { return distance_[static_cast<std::size_t>(cell)]; }
  bool reached(int cell) const { return distance(cell) != kUnreached; }
  /// The cells the last search reached, in the order reached.
  const std::vector<int>& order() const { return order_; }

 private:
  void reset() {
    for (const int cell : order_) distance_[static_cast<std::size_t>(cell)] = kUnreached;
    order_.clear();
  }

  void reach(int cell, int steps) {
    distance_[static_cast<std::size_t>(cell)] = steps;
    order_.push_back(cell);
  }

  const Grid* grid_;
  std::vector<int> distance_;
  std::vector<int> order_;
};

}  // namespace gridsweep
