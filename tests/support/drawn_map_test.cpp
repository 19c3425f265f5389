// The drawing convention itself, since every drawn test leans on it.
#include "tests/support/drawn_map.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace gridsweep::testing_support {
namespace {

TEST(DrawnMap, MarkersAreFreeStartsInMarkerOrder) {
  const Problem problem = drawn_problem(R"(
.1#
0..
)");
  ASSERT_EQ(problem.grid().rows(), 2);
  ASSERT_EQ(problem.grid().cols(), 3);
  EXPECT_EQ(problem.grid().free_count(), 5);
  EXPECT_FALSE(problem.grid().is_free(Cell{0, 2}));
  ASSERT_EQ(problem.robot_count(), 2);
  EXPECT_EQ(problem.robots()[0].id, "r0");
  EXPECT_EQ(problem.robots()[0].start, (Cell{1, 0}));
  EXPECT_EQ(problem.robots()[1].id, "r1");
  EXPECT_EQ(problem.robots()[1].start, (Cell{0, 1}));
  EXPECT_TRUE(problem.grid().is_free(problem.robots()[1].start));
}

TEST(DrawnMap, LettersFollowTheDigits) {
  const Problem problem = drawn_problem("B0123456789A\n");
  ASSERT_EQ(problem.robot_count(), 12);
  EXPECT_EQ(problem.robots()[10].id, "r10");
  EXPECT_EQ(problem.robots()[10].start, (Cell{0, 11}));
  EXPECT_EQ(problem.robots()[11].id, "r11");
  EXPECT_EQ(problem.robots()[11].start, (Cell{0, 0}));
}

TEST(DrawnMap, RowsSkipBlankLinesAndKeepTheLastUnterminatedOne) {
  EXPECT_EQ(drawing_rows("\n.#\n\n#.\n"), (std::vector<std::string>{".#", "#."}));
  EXPECT_EQ(drawing_rows(".?\n#."), (std::vector<std::string>{".?", "#."}));
}

TEST(DrawnMap, RefusesAMarkerDrawnTwice) { EXPECT_THROW(drawn_problem("0..0\n"), std::invalid_argument); }

TEST(DrawnMap, RefusesAGapInTheMarkers) { EXPECT_THROW(drawn_problem("0..2\n"), std::invalid_argument); }

TEST(DrawnMap, RefusesOtherCharactersAndRaggedRows) {
  EXPECT_THROW(drawn_problem("0.a.\n"), std::invalid_argument);
  EXPECT_THROW(drawn_problem("0...\n..\n"), std::invalid_argument);
}

}  // namespace
}  // namespace gridsweep::testing_support
