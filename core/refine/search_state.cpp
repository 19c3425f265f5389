#include "core/refine/search_state.hpp"

#include <algorithm>
#include <array>

namespace gridsweep::refine_detail {

double SearchState::objective() const {
  double worst = 0.0;
  for (const PathCost& c : cost) worst = std::max(worst, c.time);
  return worst;
}

double SearchState::total() const {
  double sum = 0.0;
  for (const PathCost& c : cost) sum += c.time;
  return sum;
}

bool SearchState::beats(const SearchState& other) const {
  if (objective() < other.objective() - kEps) return true;
  if (objective() > other.objective() + kEps) return false;
  return total() < other.total() - kEps;
}

void list_cells(SearchState& s, int grid_cells) {
  for (auto& cells : s.cells) cells.clear();
  for (int i = 0; i < grid_cells; ++i) {
    const int r = s.owner[static_cast<std::size_t>(i)];
    if (r != kNoOwner) s.cells[static_cast<std::size_t>(r)].push_back(i);
  }
}

std::vector<int> neighbours(const Grid& grid, const SearchState& s, int r) {
  std::vector<char> seen(s.cells.size(), 0);
  std::vector<int> out;
  std::array<int, 4> next{};
  for (int c : s.cells_of(r)) {
    const int n = grid.free_neighbours(c, next);
    for (int k = 0; k < n; ++k) {
      const int q = s.owner[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])];
      if (q != kNoOwner && q != r && seen[static_cast<std::size_t>(q)] == 0) {
        seen[static_cast<std::size_t>(q)] = 1;
        out.push_back(q);
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return s.time_of(a) < s.time_of(b); });
  return out;
}

}  // namespace gridsweep::refine_detail
