#include "core/refine/hand_over.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "core/refine/blocks.hpp"

namespace gridsweep::refine_detail {

namespace {

/// a's cells other than its start next to b's sub-area.
std::vector<int> boundary_seeds(const Grid& grid, const SearchState& s, int a, int b, int start) {
  std::vector<int> seeds;
  std::array<int, 4> next{};
  for (int c : s.cells_of(a)) {
    if (c == start) continue;
    const int n = grid.free_neighbours(c, next);
    for (int m = 0; m < n; ++m) {
      if (s.owner[static_cast<std::size_t>(next[static_cast<std::size_t>(m)])] == b) {
        seeds.push_back(c);
        break;
      }
    }
  }
  return seeds;
}

}  // namespace

bool CellPicker::adjacent(int i, int j) const {
  const Cell a = problem_.grid().cell(i);
  const Cell b = problem_.grid().cell(j);
  return std::abs(a.row - b.row) + std::abs(a.col - b.col) == 1;
}

PickedCells CellPicker::pick(const SearchState& s, int a, int b, int k, bool blob, int parity,
                             std::mt19937_64& rng) {
  const Grid& grid = problem_.grid();
  const int start = problem_.start_index(a);
  std::vector<int> seeds = boundary_seeds(grid, s, a, b, start);
  if (seeds.empty()) return {};
  if (blob)
    seeds = {seeds[static_cast<std::size_t>(
        std::uniform_int_distribution<int>(0, static_cast<int>(seeds.size()) - 1)(rng))]};
  const int taken = fresh_stamp();
  const int queued = fresh_stamp();
  auto owned_by_a = [&](int j) { return j != start && s.owner[static_cast<std::size_t>(j)] == a; };
  std::vector<int> moved;
  std::vector<int> frontier = seeds;
  std::array<int, 4> next{};
  for (int c : seeds) stamp_[static_cast<std::size_t>(c)] = queued;
  for (std::size_t h = 0; h < frontier.size() && static_cast<int>(moved.size()) < k; ++h) {
    const int c = frontier[h];
    if (stamp_[static_cast<std::size_t>(c)] == taken) continue;
    std::array<int, 4> group{c};
    int count = 1;
    if (parity != kSingleCells) {
      const Block block = block_of(grid, c, parity);
      // Mates join only next to a cell already in the group, so the
      // moved cells stay connected to b.
      for (int pass = 0; pass < 2; ++pass) {
        for (int m = 0; m < block.count; ++m) {
          const int j = block.cells[static_cast<std::size_t>(m)];
          const bool in_group = std::find(group.begin(), group.begin() + count, j) != group.begin() + count;
          if (in_group || !owned_by_a(j) || stamp_[static_cast<std::size_t>(j)] == taken) continue;
          for (int g = 0; g < count; ++g) {
            if (adjacent(j, group[static_cast<std::size_t>(g)])) {
              group[static_cast<std::size_t>(count++)] = j;
              break;
            }
          }
        }
      }
    }
    for (int g = 0; g < count; ++g) {
      stamp_[static_cast<std::size_t>(group[static_cast<std::size_t>(g)])] = taken;
      moved.push_back(group[static_cast<std::size_t>(g)]);
    }
    for (int g = 0; g < count; ++g) {
      const int n = grid.free_neighbours(group[static_cast<std::size_t>(g)], next);
      for (int m = 0; m < n; ++m) {
        const int j = next[static_cast<std::size_t>(m)];
        const int st = stamp_[static_cast<std::size_t>(j)];
        if (owned_by_a(j) && st != taken && st != queued) {
          stamp_[static_cast<std::size_t>(j)] = queued;
          frontier.push_back(j);
        }
      }
    }
  }
  add_cut_off(s, a, start, taken, moved);
  if (moved.size() >= s.cells_of(a).size()) return {};
  return PickedCells{.cells = std::move(moved), .stamp = taken};
}

void CellPicker::add_cut_off(const SearchState& s, int a, int start, int taken, std::vector<int>& moved) {
  const int reached = fresh_stamp();
  std::vector<int> queue{start};
  stamp_[static_cast<std::size_t>(start)] = reached;
  std::array<int, 4> next{};
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int n = problem_.grid().free_neighbours(queue[h], next);
    for (int m = 0; m < n; ++m) {
      const int j = next[static_cast<std::size_t>(m)];
      const int st = stamp_[static_cast<std::size_t>(j)];
      if (s.owner[static_cast<std::size_t>(j)] == a && st != taken && st != reached) {
        stamp_[static_cast<std::size_t>(j)] = reached;
        queue.push_back(j);
      }
    }
  }
  for (int c : s.cells_of(a)) {
    const int st = stamp_[static_cast<std::size_t>(c)];
    if (st != taken && st != reached) {
      stamp_[static_cast<std::size_t>(c)] = taken;
      moved.push_back(c);
    }
  }
}

CellsAfter CellPicker::cells_after(const SearchState& s, int a, int b, const PickedCells& picked) const {
  CellsAfter out;
  for (int c : s.cells_of(a)) {
    if (stamp_[static_cast<std::size_t>(c)] != picked.stamp) out.donor.push_back(c);
  }
  out.receiver = s.cells_of(b);
  out.receiver.insert(out.receiver.end(), picked.cells.begin(), picked.cells.end());
  std::sort(out.receiver.begin(), out.receiver.end());
  return out;
}

}  // namespace gridsweep::refine_detail
