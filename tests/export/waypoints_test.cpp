// Turning points of grid paths: the first and last cell, only cells where
// the direction changes, and the path again when the legs are walked.
#include <cmath>
#include <numbers>
#include <random>

#include "core/metrics.hpp"
#include "core/world/waypoints.hpp"
#include "export_support.hpp"

namespace gridsweep::api::testing {
namespace {

Cell step_of(Cell from, Cell to) { return {to.row - from.row, to.col - from.col}; }

// Every rule of turning_points, each failure naming the index and the rule.
::testing::AssertionResult turning_points_hold(const std::vector<Cell>& path) {
  const std::vector<Cell> points = turning_points(path);
  if (points.empty()) return ::testing::AssertionFailure() << "no turning points";
  if (points.front() != path.front())
    return ::testing::AssertionFailure() << "the first point is not the start";
  if (points.back() != path.back()) return ::testing::AssertionFailure() << "the last point is not the end";
  if (path.size() == 1 && points.size() != 1)
    return ::testing::AssertionFailure() << "a lone cell gives one point";
  if (cells_through(points) != path)
    return ::testing::AssertionFailure() << "walking the legs gives another path";
  std::size_t at = 1;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const bool turns = step_of(path[i - 1], path[i]) != step_of(path[i], path[i + 1]);
    if (!turns) continue;
    if (at + 1 >= points.size() || points[at] != path[i]) {
      return ::testing::AssertionFailure()
             << "path cell " << i << " " << to_string(path[i]) << " turns but is not the next turning point";
    }
    ++at;
  }
  if (path.size() > 1 && at + 1 != points.size()) {
    return ::testing::AssertionFailure()
           << points.size() - at - 1 << " turning points where the path goes straight";
  }
  return ::testing::AssertionSuccess();
}

TEST(TurningPoints, OfADrawnPathWithATurnAndAReversal) {
  // Right along row 0, down to row 1, left, then back right: the reversal
  // cell [1, 1] is a turning point too.
  const std::vector<Cell> path = {{0, 0}, {0, 1}, {0, 2}, {1, 2}, {1, 1}, {1, 2}, {1, 3}};
  const std::vector<Cell> expected = {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {1, 3}};
  EXPECT_EQ(turning_points(path), expected);
  EXPECT_TRUE(turning_points_hold(path));
}

TEST(TurningPoints, OfAStraightPathAreItsEnds) {
  const std::vector<Cell> path = {{2, 0}, {2, 1}, {2, 2}, {2, 3}};
  EXPECT_EQ(turning_points(path), (std::vector<Cell>{{2, 0}, {2, 3}}));
}

TEST(TurningPoints, OfALoneCellIsThatCell) {
  EXPECT_EQ(turning_points({{4, 5}}), (std::vector<Cell>{{4, 5}}));
  EXPECT_EQ(cells_through({{4, 5}}), (std::vector<Cell>{{4, 5}}));
}

TEST(TurningPoints, HoldOnSeededRandomWalks) {
  std::mt19937 engine(20261214);
  for (int walk = 0; walk < 300; ++walk) {
    std::vector<Cell> path = {{0, 0}};
    const int length = 1 + static_cast<int>(engine() % 60);
    for (int i = 1; i < length; ++i) {
      const Cell step = kSteps[engine() % 4];
      path.push_back({path.back().row + step.row, path.back().col + step.col});
    }
    EXPECT_TRUE(turning_points_hold(path)) << "walk " << walk;
  }
}

TEST(TurningPoints, HoldOnEveryPlannedPath) {
  for (const auto ascii : test_maps()) {
    for (int robots = 1; robots <= 3; ++robots) {
      const PlanRequest request = world_request(ascii, seeded_robots(ascii, robots, 7u + robots), 0.5, {});
      const Plan plan = gridsweep::plan(request.problem, request.options);
      for (const CoveragePath& path : plan.paths) EXPECT_TRUE(turning_points_hold(path.cells)) << ascii;
    }
  }
}

TEST(TurningPoints, WalkingRefusesADiagonalLeg) {
  EXPECT_THROW(cells_through({{0, 0}, {1, 1}}), std::invalid_argument);
}

TEST(LeavingHeadings, FaceTheNextPointAndKeepTheLastLeg) {
  const MapFrame frame{0.5, {1.0, 2.0, 0.0}, 4, 4};
  // Right, then up the map (row numbers fall), then left.
  const std::vector<Cell> points = {{3, 0}, {3, 2}, {1, 2}, {1, 0}};
  const std::vector<double> headings = leaving_headings(frame, points);
  ASSERT_EQ(headings.size(), 4u);
  EXPECT_DOUBLE_EQ(headings[0], 0.0);
  EXPECT_DOUBLE_EQ(headings[1], std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(std::abs(headings[2]), std::numbers::pi);
  EXPECT_DOUBLE_EQ(headings[3], headings[2]);
}

TEST(LeavingHeadings, TurnWithTheMapAndFaceItsAxisAlone) {
  const MapFrame frame{1.0, {0.0, 0.0, 0.5}, 3, 3};
  const auto headings = leaving_headings(frame, {{2, 0}, {2, 2}});
  EXPECT_DOUBLE_EQ(headings[0], 0.5);
  EXPECT_DOUBLE_EQ(leaving_headings(frame, {{1, 1}}).front(), 0.5);
}

// A waypoint in metres snaps back to its own cell, in a rotated and
// shifted frame too.
TEST(Waypoints, RoundTripMetresToCellToMetres) {
  for (const Pose2D origin : {Pose2D{0.0, 0.0, 0.0}, Pose2D{-10.0, -5.0, 0.0}, Pose2D{3.2, -1.1, 0.7}}) {
    for (const auto ascii : test_maps()) {
      const PlanRequest request = world_request(ascii, seeded_robots(ascii, 2, 3u), 0.3, origin);
      const nlohmann::json response = planned(request);
      for (const auto& robot : response["robots"]) {
        const std::vector<Cell> points = turning_points(cells_of(robot["path"]));
        ASSERT_EQ(robot["waypoints"].size(), points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
          const Point2D at{robot["waypoints"][i][0].get<double>(), robot["waypoints"][i][1].get<double>()};
          const auto cell = cell_at(*request.frame, at);
          ASSERT_TRUE(cell.has_value()) << robot["id"] << " waypoint " << i;
          EXPECT_EQ(*cell, points[i]) << robot["id"] << " waypoint " << i;
          const Point2D back = cell_centre(*request.frame, *cell);
          EXPECT_NEAR(back.x, at.x, 1e-6);
          EXPECT_NEAR(back.y, at.y, 1e-6);
        }
      }
    }
  }
}

}  // namespace
}  // namespace gridsweep::api::testing
