// plan_area_path's shortcuts: a path rebuilt or polished from candidates
// already weighed is the one a full call plans.
#include "core/refine/area_path.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::AreaPath;
using refine_detail::AreaPathQuery;
using refine_detail::PathChoice;
using refine_detail::PathEffort;
using refine_detail::PathVariant;
using refine_detail::plan_area_path;
using refine_detail::plan_area_path_from;
using testing_support::random_area;

PathEffort every_variant(bool walks) { return PathEffort{{-1, -1, PathVariant::Kind::kAny}, walks}; }

AreaPathQuery query_of(const testing_support::RandomArea& a, double turn_cost, const PathEffort& effort,
                       bool keep_weighed) {
  return AreaPathQuery{.grid = a.grid,
                       .cells = a.cells,
                       .start = a.start,
                       .turn_cost = turn_cost,
                       .speed = 1.0,
                       .effort = effort,
                       .keep_weighed = keep_weighed,
                       .tables = nullptr};
}

TEST(PlanAreaPathFrom, GivesTheFullCallsPathForEachPolishAndTurnRule) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto a = random_area(seed, 6 + static_cast<int>(seed % 11), 6 + static_cast<int>(seed % 9),
                               static_cast<int>(seed % 30));
    const bool walks = seed % 2 == 0;
    const AreaPath plain = plan_area_path(query_of(a, 0.0, every_variant(walks), true));
    const std::vector<PathChoice>& weighed = plain.weighed;
    ASSERT_FALSE(weighed.empty());
    const auto shortest = static_cast<double>(plain.path.cells.size());
    for (const double within : {0.0, shortest, shortest + 6.0}) {
      for (const int kicks : {-1, 0, 20}) {
        PathEffort effort = every_variant(walks);
        effort.turns_within = within;
        effort.polish_kicks = kicks;
        effort.polish_seed = seed;
        const std::string label = "seed " + std::to_string(seed) + " within " + std::to_string(within) +
                                  " kicks " + std::to_string(kicks);
        const AreaPath full = plan_area_path(query_of(a, 0.0, effort, false));
        const AreaPath from = plan_area_path_from(query_of(a, 0.0, effort, false), weighed);
        EXPECT_EQ(from.path.cells, full.path.cells) << label;
        EXPECT_EQ(from.chosen.parity, full.chosen.parity) << label;
        EXPECT_EQ(from.chosen.rows_first, full.chosen.rows_first) << label;
        EXPECT_EQ(from.chosen.kind, full.chosen.kind) << label;
      }
    }
  }
}

TEST(RebuiltAreaPath, RebuildsEachWeighedCandidateAtTheCostItWasWeighed) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto a = random_area(seed, 12, 12, static_cast<int>(seed % 25));
    const AreaPath planned = plan_area_path(query_of(a, 1.0, every_variant(true), true));
    for (const PathChoice& choice : planned.weighed) {
      const CoveragePath path = refine_detail::rebuilt_area_path(a.grid, a.cells, a.start, choice);
      const refine_detail::PathCost cost = refine_detail::cost_of(path, 1.0, 1.0);
      EXPECT_EQ(cost.length, choice.cost.length) << "seed " << seed;
      EXPECT_EQ(cost.turns, choice.cost.turns) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace gridsweep
