// The distance tables a polish keeps (DistanceCache): a table derived from
// a kept one equals one measured from scratch.
#include "core/refine/distance_table.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/refine/walk_polish.hpp"
#include "tests/refine/local_walks.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::crop;
using refine_detail::LocalArea;
using refine_detail::polish_walk;
using refine_detail::PolishEffort;
using testing_support::breadth_first_walk;
using testing_support::random_local_area;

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
  const LocalArea area = random_local_area(2, 20, 20, 10);
  const std::size_t table_bytes = area.cells.size() * area.cells.size() * sizeof(std::uint16_t);
  refine_detail::DistanceCache cache(table_bytes);
  polish_walk(area, breadth_first_walk(area), PolishEffort{0, 1, 0}, &cache);
  ASSERT_NE(cache.find(cache_key(area)), nullptr);
  const LocalArea other = random_local_area(3, 20, 20, 10);
  polish_walk(other, breadth_first_walk(other), PolishEffort{0, 1, 0}, &cache);
  EXPECT_NE(cache.find(cache_key(other)), nullptr);
  EXPECT_EQ(cache.find(cache_key(area)), nullptr) << "the older table made way";
}

}  // namespace
}  // namespace gridsweep
