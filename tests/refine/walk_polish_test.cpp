// The iterated local search that shortens covering walks.
#include "core/refine/walk_polish.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/refine/area_path.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::crop;
using refine_detail::LocalArea;
using refine_detail::polish_walk;
using refine_detail::PolishEffort;

/// The largest region of a random grid with about `blocked` percent
/// obstacles, as a local area from its first cell.
LocalArea random_area(std::uint64_t seed, int rows, int cols, int blocked) {
  std::mt19937_64 rng(seed);
  const Grid grid = testing_support::random_obstacle_grid(rng, rows, cols, blocked);
  const std::vector<int> region = testing_support::largest_free_region(grid);
  std::vector<int> cells = region;
  std::sort(cells.begin(), cells.end());
  return crop(grid, cells, region.front(), 0, 0);
}

/// A poor covering walk to start from: the breadth-first order of the
/// cells, each reached from the last by a shortest path.
std::vector<int> breadth_first_walk(const LocalArea& area) {
  const std::vector<int> order = testing_support::free_region_walk(area.grid, area.start);
  std::vector<int> walk{order.front()};
  for (std::size_t k = 1; k < order.size(); ++k) {
    // The shortest path from the walk's end to the next cell: a BFS back
    // from that cell.
    std::vector<int> parent(static_cast<std::size_t>(area.grid.size()), -1);
    std::vector<int> queue{order[k]};
    parent[static_cast<std::size_t>(order[k])] = order[k];
    std::array<int, 4> next{};
    for (std::size_t h = 0; h < queue.size() && parent[static_cast<std::size_t>(walk.back())] < 0; ++h) {
      const int n = area.grid.free_neighbours(queue[h], next);
      for (int m = 0; m < n; ++m) {
        const int j = next[static_cast<std::size_t>(m)];
        if (parent[static_cast<std::size_t>(j)] < 0) {
          parent[static_cast<std::size_t>(j)] = queue[h];
          queue.push_back(j);
        }
      }
    }
    for (int c = walk.back(); c != order[k];) {
      c = parent[static_cast<std::size_t>(c)];
      walk.push_back(c);
    }
  }
  return walk;
}

bool adjacent(const Grid& grid, int a, int b) {
  const Cell x = grid.cell(a);
  const Cell y = grid.cell(b);
  return std::abs(x.row - y.row) + std::abs(x.col - y.col) == 1;
}

void expect_covering_walk(const LocalArea& area, const std::vector<int>& walk, const std::string& label) {
  ASSERT_FALSE(walk.empty()) << label;
  EXPECT_EQ(walk.front(), area.start) << label;
  std::vector<char> seen(static_cast<std::size_t>(area.grid.size()), 0);
  for (std::size_t k = 0; k < walk.size(); ++k) {
    ASSERT_TRUE(area.grid.is_free(area.grid.cell(walk[k]))) << label << " step " << k;
    if (k > 0) {
      ASSERT_TRUE(adjacent(area.grid, walk[k - 1], walk[k])) << label << " step " << k;
    }
    seen[static_cast<std::size_t>(walk[k])] = 1;
  }
  for (int c : area.cells) EXPECT_EQ(seen[static_cast<std::size_t>(c)], 1) << label << " misses " << c;
}

TEST(WalkPolish, KeepsCoveringWalksValidAndNeverLonger) {
  int shortened = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const LocalArea area = random_area(seed, 8 + static_cast<int>(seed % 17), 8 + static_cast<int>(seed % 13),
                                       static_cast<int>(seed % 35));
    const std::vector<int> start_walk = breadth_first_walk(area);
    const std::string label = "seed " + std::to_string(seed);
    expect_covering_walk(area, start_walk, label + " (input)");
    const std::vector<int> polished = polish_walk(area, start_walk, PolishEffort{50, seed, 0});
    expect_covering_walk(area, polished, label);
    EXPECT_LE(polished.size(), start_walk.size()) << label;
    if (polished.size() < start_walk.size()) ++shortened;
  }
  // A breadth-first order jumps back and forth across the area, so nearly
  // every walk has slack to take out.
  EXPECT_GE(shortened, 50);
}

TEST(WalkPolish, SameSeedSameWalk) {
  const LocalArea area = random_area(11, 20, 20, 20);
  const std::vector<int> walk = breadth_first_walk(area);
  EXPECT_EQ(polish_walk(area, walk, PolishEffort{100, 5, 0}),
            polish_walk(area, walk, PolishEffort{100, 5, 0}));
}

TEST(WalkPolish, MoreKicksNeverLonger) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const LocalArea area = random_area(seed, 16, 16, 25);
    const std::vector<int> walk = breadth_first_walk(area);
    const std::size_t descent_only = polish_walk(area, walk, PolishEffort{0, seed, 0}).size();
    EXPECT_LE(polish_walk(area, walk, PolishEffort{200, seed, 0}).size(), descent_only) << "seed " << seed;
  }
}

TEST(WalkPolish, StopsOnceTheTargetIsReached) {
  const LocalArea area = random_area(3, 20, 20, 20);
  const std::vector<int> walk = breadth_first_walk(area);
  const std::size_t shortest = polish_walk(area, walk, PolishEffort{200, 1, 0}).size();
  ASSERT_LT(shortest + 20, walk.size());
  const int target = static_cast<int>(walk.size()) - 10;
  const std::vector<int> enough = polish_walk(area, walk, PolishEffort{200, 1, target});
  expect_covering_walk(area, enough, "target");
  EXPECT_LE(static_cast<int>(enough.size()), target);
  EXPECT_GT(enough.size(), shortest);
}

TEST(WalkPolish, HamiltonianRectangleNeedsNoRevisit) {
  const Grid grid(6, 9, std::vector<bool>(54, false));
  std::vector<int> cells(54);
  for (int i = 0; i < 54; ++i) cells[static_cast<std::size_t>(i)] = i;
  const LocalArea area = crop(grid, cells, 0, 0, 0);
  const std::vector<int> polished = polish_walk(area, breadth_first_walk(area), PolishEffort{300, 2, 0});
  expect_covering_walk(area, polished, "6x9");
  EXPECT_EQ(polished.size(), 54U);
}

TEST(WalkPolish, TinyAndForeignWalksComeBackAsGiven) {
  const Grid grid(1, 2, std::vector<bool>(2, false));
  const LocalArea two = crop(grid, {0, 1}, 0, 0, 0);
  const std::vector<int> walk{two.start, two.start == 0 ? 1 : 0};
  EXPECT_EQ(polish_walk(two, walk, PolishEffort{10, 1, 0}), walk);
  const LocalArea area = random_area(4, 10, 10, 10);
  const std::vector<int> missing_cells{area.start};
  EXPECT_EQ(polish_walk(area, missing_cells, PolishEffort{10, 1, 0}), missing_cells);
}

// A sub-area that lost some cells and gained others: the old walk's order
// is kept where it can be and the result covers the new area.
TEST(RepairWalk, CoversTheNewAreaFromTheOldWalk) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const LocalArea before = random_area(seed, 14, 14, 15);
    const std::vector<int> old_walk =
        polish_walk(before, breadth_first_walk(before), PolishEffort{20, seed, 0});
    // The new area: the same map with the old walk's last few cells gone
    // (they can go without cutting the area off from the start, as the
    // walk reached them last) and so a different set of cells.
    std::vector<bool> blocked(static_cast<std::size_t>(before.grid.size()), true);
    for (int c : before.cells) blocked[static_cast<std::size_t>(c)] = false;
    const std::size_t dropped = std::min<std::size_t>(5, old_walk.size() / 4);
    for (std::size_t k = old_walk.size() - dropped; k < old_walk.size(); ++k)
      blocked[static_cast<std::size_t>(old_walk[k])] = true;
    blocked[static_cast<std::size_t>(before.start)] = false;
    const Grid grid(before.grid.rows(), before.grid.cols(), blocked);
    const std::vector<int> region = testing_support::free_region_walk(grid, before.start);
    std::vector<int> cells = region;
    std::sort(cells.begin(), cells.end());
    const LocalArea after = crop(grid, cells, before.start, 0, 0);
    std::vector<int> old_in_after;
    for (int c : old_walk) {
      const Cell g = before.to_global(before.grid.cell(c));
      const Cell l{g.row - after.row0, g.col - after.col0};
      if (after.grid.contains(l)) old_in_after.push_back(after.grid.index(l));
    }
    const std::vector<int> repaired =
        refine_detail::repair_walk(after, old_in_after, PolishEffort{20, seed, 0});
    expect_covering_walk(after, repaired, "seed " + std::to_string(seed));
  }
}

TEST(RepairWalk, InsertsCellsTheOldWalkNeverSaw) {
  const LocalArea area = random_area(9, 12, 12, 10);
  // Only the start: every other cell is inserted.
  const std::vector<int> repaired = refine_detail::repair_walk(area, {area.start}, PolishEffort{50, 1, 0});
  expect_covering_walk(area, repaired, "from the start alone");
}

/// The first `count` cells of a breadth-first walk of the largest region
/// of a seeded random grid (a connected area), cropped from that grid.
LocalArea breadth_first_part(const Grid& grid, const std::vector<int>& order, std::size_t count) {
  std::vector<int> cells(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
  std::sort(cells.begin(), cells.end());
  return crop(grid, cells, order.front(), 0, 0);
}

std::vector<std::int64_t> cache_key(const LocalArea& area) {
  std::vector<std::int64_t> key;
  for (int c : area.cells) {
    const Cell g = area.to_global(area.grid.cell(c));
    key.push_back(static_cast<std::int64_t>(g.row) * (std::int64_t{1} << 32) + g.col);
  }
  return key;
}

/// A seeded random map and its largest region in breadth-first order, so
/// that the region's prefixes are connected areas (none when it is small).
struct Region {
  Grid grid;
  std::vector<int> order;
};

Region random_region(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int rows = 8 + static_cast<int>(seed % 13);
  const int cols = 8 + static_cast<int>(seed % 11);
  Region region{testing_support::random_obstacle_grid(rng, rows, cols, 25), {}};
  region.order = testing_support::largest_free_region(region.grid);
  if (region.order.size() < 20) region.order.clear();
  return region;
}

/// `after` polished with a cache that kept `before`'s table, and with an
/// empty one: the same walk and exactly the same table, the first derived.
void expect_derived_as_from_scratch(const LocalArea& before, const LocalArea& after, std::uint64_t seed) {
  const std::string label = "seed " + std::to_string(seed);
  refine_detail::DistanceCache kept;
  polish_walk(before, breadth_first_walk(before), PolishEffort{5, seed, 0}, &kept);
  const std::vector<int> with_kept =
      polish_walk(after, breadth_first_walk(after), PolishEffort{20, seed, 0}, &kept);
  refine_detail::DistanceCache fresh;
  EXPECT_EQ(with_kept, polish_walk(after, breadth_first_walk(after), PolishEffort{20, seed, 0}, &fresh))
      << label;
  EXPECT_EQ(with_kept, polish_walk(after, breadth_first_walk(after), PolishEffort{20, seed, 0})) << label;
  EXPECT_EQ(kept.counts().derived, 1) << label;
  EXPECT_EQ(fresh.counts().derived, 0) << label;
  const auto derived = kept.find(cache_key(after));
  const auto scratch = fresh.find(cache_key(after));
  ASSERT_NE(derived, nullptr) << label;
  ASSERT_NE(scratch, nullptr) << label;
  EXPECT_EQ(derived->dist, scratch->dist) << label;
  EXPECT_EQ(derived->near, scratch->near) << label;
  const int found = kept.counts().found;
  EXPECT_EQ(kept.find(cache_key(after)), derived) << label << ": the kept table comes back";
  EXPECT_EQ(kept.counts().found, found + 1) << label;
}

// A table extended from a kept one (the area gained 1 to 8 cells) holds
// exactly the distances and near lists of one measured from scratch.
TEST(DistanceCache, ExtendedTablesEqualTablesFromScratch) {
  int areas = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Region r = random_region(seed);
    if (r.order.empty()) continue;
    const std::size_t gained = 1 + seed % 8;
    expect_derived_as_from_scratch(breadth_first_part(r.grid, r.order, r.order.size() - gained),
                                   breadth_first_part(r.grid, r.order, r.order.size()), seed);
    ++areas;
  }
  EXPECT_GE(areas, 30);
}

// The same for an area that lost 1 to 8 cells since its table was kept:
// only the sources whose paths the lost cells lengthen are searched again.
TEST(DistanceCache, ShrunkTablesEqualTablesFromScratch) {
  int areas = 0;
  for (std::uint64_t seed = 101; seed <= 140; ++seed) {
    const Region r = random_region(seed);
    if (r.order.empty()) continue;
    const std::size_t lost = 1 + seed % 8;
    expect_derived_as_from_scratch(breadth_first_part(r.grid, r.order, r.order.size()),
                                   breadth_first_part(r.grid, r.order, r.order.size() - lost), seed);
    ++areas;
  }
  EXPECT_GE(areas, 30);
}

// A cell gone from the middle of a corridor cuts the area in two: the
// kept table cannot be shrunk to it, and the polish leaves the walk as it
// would without a cache.
TEST(DistanceCache, AnAreaCutInTwoIsNotShrunkInto) {
  const Grid grid(1, 9, std::vector<bool>(9, false));
  std::vector<int> all(9);
  for (int i = 0; i < 9; ++i) all[static_cast<std::size_t>(i)] = i;
  const LocalArea corridor = crop(grid, all, 0, 0, 0);
  refine_detail::DistanceCache kept;
  polish_walk(corridor, all, PolishEffort{5, 1, 0}, &kept);
  ASSERT_EQ(kept.counts().measured, 1);
  std::vector<int> cut = all;
  cut.erase(cut.begin() + 4);
  const LocalArea two_parts = crop(grid, cut, 0, 0, 0);
  const std::vector<int> walk = {0, 1, 2, 3};
  EXPECT_EQ(polish_walk(two_parts, walk, PolishEffort{5, 1, 0}, &kept), walk);
  EXPECT_EQ(refine_detail::repair_walk(two_parts, walk, PolishEffort{5, 1, 0}, &kept), std::vector<int>{});
  EXPECT_EQ(kept.counts().derived, 0);
  EXPECT_EQ(kept.find(cache_key(two_parts)), nullptr);
}

TEST(DistanceCache, KeepsNoMoreThanItsBytes) {
  const LocalArea area = random_area(2, 20, 20, 10);
  const std::size_t table_bytes = area.cells.size() * area.cells.size() * sizeof(std::uint16_t);
  refine_detail::DistanceCache cache(table_bytes);
  polish_walk(area, breadth_first_walk(area), PolishEffort{0, 1, 0}, &cache);
  ASSERT_NE(cache.find(cache_key(area)), nullptr);
  const LocalArea other = random_area(3, 20, 20, 10);
  polish_walk(other, breadth_first_walk(other), PolishEffort{0, 1, 0}, &cache);
  EXPECT_NE(cache.find(cache_key(other)), nullptr);
  EXPECT_EQ(cache.find(cache_key(area)), nullptr) << "the older table made way";
}

// Crop keeps the area as the local grid's free cells, listed ascending and
// with the start in place, whatever the padding and the order the cells
// come in (it sorts only when they are not ascending already).
TEST(Crop, KeepsTheAreaAsTheLocalGridsFreeCellsAscending) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    const int rows = 5 + static_cast<int>(seed % 9);
    const int cols = 4 + static_cast<int>(seed % 7);
    const Grid grid = testing_support::random_obstacle_grid(rng, rows, cols, 30);
    std::vector<int> cells = testing_support::largest_free_region(grid);
    const int start = cells.front();
    std::shuffle(cells.begin(), cells.end(), rng);
    const LocalArea area =
        crop(grid, cells, start, static_cast<int>(seed % 2), static_cast<int>(seed / 2 % 2));
    EXPECT_TRUE(std::is_sorted(area.cells.begin(), area.cells.end())) << "seed " << seed;
    EXPECT_EQ(static_cast<int>(area.cells.size()), area.grid.free_count()) << "seed " << seed;
    for (int c : area.cells) EXPECT_TRUE(area.grid.is_free(c)) << "seed " << seed << ", cell " << c;
    EXPECT_EQ(area.to_global(area.grid.cell(area.start)), grid.cell(start)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace gridsweep
