// Every rule of validate() on many seeded generated maps, for each
// partitioner, with and without refinement.
#include <gtest/gtest.h>

#include "core/planner.hpp"
#include "tests/property_count.hpp"
#include "tests/support/generated_maps.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep {
namespace {

using testing_support::generated_problem;
using testing_support::is_valid_plan;
using testing_support::MapSpec;

class GeneratedMaps : public ::testing::TestWithParam<PartitionerKind> {};

MapSpec spec_for(int k) { return testing_support::varied_spec(k, 1000); }

void expect_valid_plans_on_200_maps(PartitionerKind partitioner, bool refine) {
  for (int k = 0; k < testing_support::property_map_count(200); ++k) {
    const Problem problem = generated_problem(spec_for(k));
    {
      PlanOptions options;
      options.partitioner = partitioner;
      options.refine = refine;
      // DARP's published 10000 iterations cost seconds a map; its own tests
      // run it in full, here it only has to hand ISTC a valid partition.
      options.darp.max_iter = 300;
      // plan() validates too and throws InvalidPlan; checking here as well
      // names the map that broke.
      Plan result;
      ASSERT_NO_THROW(result = plan(problem, options)) << "map " << k << " refine " << refine;
      ASSERT_TRUE(is_valid_plan(problem, result)) << "map " << k << " refine " << refine;
      EXPECT_GE(result.metrics.llp, result.metrics.lower_bound) << "map " << k;
    }
  }
}

TEST_P(GeneratedMaps, PlansObeyEveryRuleOn200Maps) { expect_valid_plans_on_200_maps(GetParam(), false); }

TEST_P(GeneratedMaps, RefinedPlansObeyEveryRuleOn200Maps) {
  expect_valid_plans_on_200_maps(GetParam(), true);
}

TEST_P(GeneratedMaps, SameInputGivesSamePlan) {
  for (int k = 0; k < 40; ++k) {
    const Problem problem = generated_problem(spec_for(k * 5));
    PlanOptions options;
    options.partitioner = GetParam();
    options.refine = false;
    options.darp.max_iter = 300;
    const Plan a = plan(problem, options);
    const Plan b = plan(problem, options);
    ASSERT_EQ(a.partition.owner, b.partition.owner) << "map " << k;
    for (std::size_t r = 0; r < a.paths.size(); ++r)
      ASSERT_EQ(a.paths[r].cells, b.paths[r].cells) << "map " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(AllPartitioners, GeneratedMaps,
                         ::testing::Values(PartitionerKind::kRpep, PartitionerKind::kDarp,
                                           PartitionerKind::kVoronoi),
                         [](const auto& test_info) { return std::string(to_string(test_info.param)); });

}  // namespace
}  // namespace gridsweep
