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
    const LocalArea area = random_local_area(seed, 8 + static_cast<int>(seed % 17),
                                             8 + static_cast<int>(seed % 13), static_cast<int>(seed % 35));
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
  const LocalArea area = random_local_area(11, 20, 20, 20);
  const std::vector<int> walk = breadth_first_walk(area);
  EXPECT_EQ(polish_walk(area, walk, PolishEffort{100, 5, 0}),
            polish_walk(area, walk, PolishEffort{100, 5, 0}));
}

TEST(WalkPolish, MoreKicksNeverLonger) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const LocalArea area = random_local_area(seed, 16, 16, 25);
    const std::vector<int> walk = breadth_first_walk(area);
    const std::size_t descent_only = polish_walk(area, walk, PolishEffort{0, seed, 0}).size();
    EXPECT_LE(polish_walk(area, walk, PolishEffort{200, seed, 0}).size(), descent_only) << "seed " << seed;
  }
}

TEST(WalkPolish, StopsOnceTheTargetIsReached) {
  const LocalArea area = random_local_area(3, 20, 20, 20);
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
  const LocalArea area = random_local_area(4, 10, 10, 10);
  const std::vector<int> missing_cells{area.start};
  EXPECT_EQ(polish_walk(area, missing_cells, PolishEffort{10, 1, 0}), missing_cells);
}

// A sub-area that lost some cells and gained others: the old walk's order
// is kept where it can be and the result covers the new area.
TEST(RepairWalk, CoversTheNewAreaFromTheOldWalk) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const LocalArea before = random_local_area(seed, 14, 14, 15);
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
  const LocalArea area = random_local_area(9, 12, 12, 10);
  // Only the start: every other cell is inserted.
  const std::vector<int> repaired = refine_detail::repair_walk(area, {area.start}, PolishEffort{50, 1, 0});
  expect_covering_walk(area, repaired, "from the start alone");
}

}  // namespace
}  // namespace gridsweep
