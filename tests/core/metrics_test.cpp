#include <gtest/gtest.h>

#include "core/metrics.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

TEST(Metrics, TurnsCountNinetyDegreesOnceAndReversalsTwice) {
  EXPECT_EQ(count_turns({{{0, 0}, {0, 1}, {0, 2}}}), 0);
  EXPECT_EQ(count_turns({{{0, 0}, {0, 1}, {1, 1}}}), 1);
  EXPECT_EQ(count_turns({{{0, 0}, {0, 1}, {0, 0}}}), 2);
  EXPECT_EQ(count_turns({{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}), 2);
  EXPECT_EQ(count_turns({{{0, 0}}}), 0);
}

TEST(Metrics, LowerBoundIsTheLargerOfShareAndDistance) {
  // 10 cells, 2 robots: share 5; farthest cell from robot 0 is 9 steps away but
  // robot 1 is near it, so distance gives 1 + 4 = 5 at most.
  const Problem shared = testing_support::drawn_problem("0.......1.\n");
  EXPECT_EQ(lower_bound(shared), 5);
  // One robot at the end of a corridor: 1 + 9 = 10 = share.
  const Problem corridor = testing_support::drawn_problem("0.........\n");
  EXPECT_EQ(lower_bound(corridor), 10);
  // Two robots side by side at one end: share 5, distance 1 + 8 = 9.
  const Problem crowded = testing_support::drawn_problem("01........\n");
  EXPECT_EQ(lower_bound(crowded), 9);
}

}  // namespace
}  // namespace gridsweep
