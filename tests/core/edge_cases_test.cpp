// Hand-drawn maps for the shapes that break planners: the smallest map,
// corridors, rings, rooms, crowded starts.
#include <gtest/gtest.h>

#include "core/planner.hpp"
#include "tests/support/drawn_map.hpp"
#include "tests/support/generated_maps.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep {
namespace {

using testing_support::drawn_problem;
using testing_support::is_valid_plan;

Plan plan_checked(const std::string& drawing, bool refine = false) {
  const Problem problem = drawn_problem(drawing);
  PlanOptions options;
  options.refine = refine;
  Plan result = plan(problem, options);
  EXPECT_TRUE(is_valid_plan(problem, result));
  return result;
}

TEST(EdgeCases, OneByOneMap) {
  const Plan p = plan_checked("0\n");
  EXPECT_EQ(p.metrics.llp, 1);
  EXPECT_EQ(p.metrics.tpt, 0);
  EXPECT_EQ(p.metrics.lower_bound, 1);
}

TEST(EdgeCases, SingleRowFromTheMiddle) {
  const Plan p = plan_checked("....0....\n");
  // Out to one end and back past the start to the other end.
  EXPECT_EQ(p.metrics.llp, 4 + 1 + 4 + 4);
  EXPECT_EQ(p.metrics.lower_bound, 9);
}

TEST(EdgeCases, SingleRowFromTheEndIsExact) {
  const Plan p = plan_checked("0........\n");
  EXPECT_EQ(p.metrics.llp, 9);
  EXPECT_EQ(p.metrics.tpt, 0);
}

TEST(EdgeCases, OpenSquareOfMegaCellsIsHamiltonian) {
  const Plan p = plan_checked(R"(
0.......
........
........
........
........
........
)");
  EXPECT_EQ(p.metrics.llp, 48);
}

TEST(EdgeCases, Ring) {
  plan_checked(R"(
0.......
.######.
.######.
........
)");
}

TEST(EdgeCases, OneWideCorridorsAndMaze) {
  plan_checked(R"(
0.#.......
#.#.####.#
#...#..#.#
###.#.##.#
#.....#..1
#.###.####
#.........
)");
}

TEST(EdgeCases, RoomsWithDoors) {
  plan_checked(R"(
0....#.....
.....#.....
...........
.....#...1.
######.####
.....#.....
..2........
.....#....3
)");
}

TEST(EdgeCases, RobotsSideBySide) {
  plan_checked(R"(
..........
....01....
....23....
..........
)");
}

TEST(EdgeCases, AsManyRobotsAsCells) {
  const Plan p = plan_checked("01\n23\n");
  EXPECT_EQ(p.metrics.llp, 1);
  EXPECT_EQ(p.metrics.total_length, 4);
}

TEST(EdgeCases, AsManyRobotsAsCellsInACorridor) {
  const Plan p = plan_checked("0123456\n");
  EXPECT_EQ(p.metrics.llp, 1);
}

TEST(EdgeCases, UnreachableCellsAreRejectedOrIgnored) {
  const Problem problem = drawn_problem(R"(
0..#..
...#..
)");
  PlanOptions options;
  EXPECT_THROW(plan(problem, options), std::invalid_argument);
  options.unreachable = UnreachablePolicy::kIgnore;
  const Plan p = plan(problem, options);
  EXPECT_EQ(p.metrics.unreachable_cells, 4);
  EXPECT_EQ(p.metrics.free_cells, 6);
  EXPECT_EQ(p.partition.owner_of(problem.grid().index({0, 5})), kNoOwner);
}

TEST(EdgeCases, ExpiredDeadlineStopsPlanning) {
  const Problem problem = testing_support::generated_problem({40, 40, 0.1, 4, 7});
  std::atomic<bool> cancelled{true};
  EXPECT_THROW(plan(problem, {}, Deadline({}, &cancelled)), DeadlineExceeded);
}

}  // namespace
}  // namespace gridsweep
