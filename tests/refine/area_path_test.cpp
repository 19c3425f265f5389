// plan_area_path's shortcuts: a path rebuilt or polished from candidates
// already weighed is the one a full call plans.
#include "core/refine/area_path.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

using refine_detail::PathChoice;
using refine_detail::PathEffort;
using refine_detail::PathVariant;
using refine_detail::plan_area_path;
using refine_detail::plan_area_path_from;
using testing_support::random_area;

PathEffort every_variant(bool walks) { return PathEffort{{-1, -1, PathVariant::Kind::kAny}, walks}; }

TEST(PlanAreaPathFrom, GivesTheFullCallsPathForEachPolishAndTurnRule) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto a = random_area(seed, 6 + static_cast<int>(seed % 11), 6 + static_cast<int>(seed % 9),
                               static_cast<int>(seed % 30));
    const bool walks = seed % 2 == 0;
    std::vector<PathChoice> weighed;
    const CoveragePath plain =
        plan_area_path(a.grid, a.cells, a.start, 0.0, 1.0, every_variant(walks), nullptr, &weighed);
    ASSERT_FALSE(weighed.empty());
    const auto shortest = static_cast<double>(plain.cells.size());
    for (const double within : {0.0, shortest, shortest + 6.0}) {
      for (const int kicks : {-1, 0, 20}) {
        PathEffort effort = every_variant(walks);
        effort.turns_within = within;
        effort.polish_kicks = kicks;
        effort.polish_seed = seed;
        const std::string label = "seed " + std::to_string(seed) + " within " + std::to_string(within) +
                                  " kicks " + std::to_string(kicks);
        PathVariant full_variant;
        PathVariant from_variant;
        const CoveragePath full = plan_area_path(a.grid, a.cells, a.start, 0.0, 1.0, effort, &full_variant);
        const CoveragePath from =
            plan_area_path_from(a.grid, a.cells, a.start, 0.0, 1.0, effort, weighed, &from_variant);
        EXPECT_EQ(from.cells, full.cells) << label;
        EXPECT_EQ(from_variant.parity, full_variant.parity) << label;
        EXPECT_EQ(from_variant.rows_first, full_variant.rows_first) << label;
        EXPECT_EQ(from_variant.kind, full_variant.kind) << label;
      }
    }
  }
}

TEST(RebuiltAreaPath, RebuildsEachWeighedCandidateAtTheCostItWasWeighed) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto a = random_area(seed, 12, 12, static_cast<int>(seed % 25));
    std::vector<PathChoice> weighed;
    plan_area_path(a.grid, a.cells, a.start, 1.0, 1.0, every_variant(true), nullptr, &weighed);
    for (const PathChoice& choice : weighed) {
      const CoveragePath path = refine_detail::rebuilt_area_path(a.grid, a.cells, a.start, choice);
      const refine_detail::PathCost cost = refine_detail::cost_of(path, 1.0, 1.0);
      EXPECT_EQ(cost.length, choice.cost.length) << "seed " << seed;
      EXPECT_EQ(cost.turns, choice.cost.turns) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace gridsweep
