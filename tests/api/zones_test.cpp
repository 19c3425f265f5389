// map.zones: no-go and skip zones as cell rectangles and polygons in
// metres, and every fault a 422 at its JSON Pointer.
#include <gtest/gtest.h>

#include "api/request.hpp"
#include "core/planner.hpp"
#include "request_test_support.hpp"

namespace gridsweep::api::testing {
namespace {

using nlohmann::json;

json zoned(json zones, json robots = json::array({robot_json("r1", 0, 0), robot_json("r2", 3, 5)})) {
  json request = request_json(R"(
......
......
......
......
)",
                              std::move(robots));
  request["map"]["zones"] = std::move(zones);
  return request;
}

const PlanRequest& accepted(const ParseResult& result) {
  if (const auto* problem = std::get_if<ProblemDetails>(&result)) {
    ADD_FAILURE() << problem->detail
                  << (problem->errors.empty()
                          ? ""
                          : " " + problem->errors.front().path + " " + problem->errors.front().message);
  }
  return std::get<PlanRequest>(result);
}

TEST(Zones, NoGoCellsAreObstaclesAndSkipCellsNeedNoCover) {
  const ParseResult parsed = parse_plan_request(zoned({{{"kind", "no_go"}, {"cells", {{2, 3}, {0, 2}}}},
                                                       {{"kind", "skip"}, {"cells", {{3, 0}, {3, 1}}}}}),
                                                {});
  const Problem& problem = accepted(parsed).problem;
  EXPECT_EQ(problem.grid().free_count(), 24 - 6);  // corners in either order
  EXPECT_FALSE(problem.grid().is_free(Cell{1, 2}));
  EXPECT_TRUE(problem.grid().is_free(Cell{3, 0}));
  EXPECT_FALSE(problem.to_cover(problem.grid().index({3, 0})));
  EXPECT_EQ(problem.cover_count(), 24 - 6 - 2);
  const Plan plan = gridsweep::plan(problem, {});
  EXPECT_EQ(plan.metrics.free_cells, 16);
  for (const auto& path : plan.paths) {
    for (const Cell cell : path.cells) EXPECT_TRUE(problem.grid().is_free(cell)) << to_string(cell);
  }
}

TEST(Zones, EachFaultHasItsPointer) {
  EXPECT_TRUE(only_field_error(zoned({{{"kind", "nogo"}, {"cells", {{1, 1}, {1, 1}}}}}), "/map/zones/0/kind",
                               "must be \"no_go\" or \"skip\", got the string \"nogo\""));
  EXPECT_TRUE(only_field_error(zoned({{{"kind", "skip"}, {"cells", {{1, 1}, {4, 1}}}}}),
                               "/map/zones/0/cells/1",
                               "must be [row, col] inside the 4x6 map, got an array of 2 items"));
  EXPECT_TRUE(
      only_field_error(zoned({{{"kind", "skip"}, {"cells", {{1, 1}}}}}), "/map/zones/0/cells",
                       "must be two corners [[r0, c0], [r1, c1]] of an inclusive rectangle, got an array "
                       "of 1 items"));
  EXPECT_TRUE(only_field_error(zoned({{{"kind", "skip"}, {"polygon", {{0, 0}, {1, 0}, {1, 1}}}}}),
                               "/map/zones/0/polygon",
                               "needs a map in metres (occupancy or image); on a map of cells give cells"));
  EXPECT_TRUE(
      only_field_error(zoned({{{"kind", "skip"}}}), "/map/zones/0",
                       "must give one of cells (a rectangle [[r0, c0], [r1, c1]]) or polygon ([[x, y], "
                       "...] in metres)"));
  EXPECT_TRUE(only_field_error(zoned(json::object()), "/map/zones",
                               "must be an array of at most 1000 zones, got an object"));
  json overlapping = json::array();
  for (int z = 0; z < 9; ++z) overlapping.push_back({{"kind", "skip"}, {"cells", {{0, 0}, {3, 5}}}});
  EXPECT_TRUE(only_field_error(zoned(overlapping), "/map/zones",
                               "covers more than 8 times the map's cells in all; merge overlapping zones"));
  const auto unknown = field_errors(zoned({{{"kind", "skip"}, {"cells", {{1, 1}, {1, 1}}}, {"kidn", 1}}}));
  ASSERT_EQ(unknown.size(), 1U);
  EXPECT_EQ(unknown[0].path, "/map/zones/0/kidn");
}

TEST(Zones, ANoGoZoneOverAStartNamesTheZoneAndTheRobot) {
  EXPECT_TRUE(only_field_error(
      zoned({{{"kind", "skip"}, {"cells", {{0, 0}, {0, 0}}}},
             {{"kind", "no_go"}, {"cells", {{2, 4}, {3, 5}}}}}),
      "/map/zones/1",
      "is a no-go zone over the start [3, 5] of robot 'r2'; a robot cannot stand in a no-go zone"));
}

TEST(Zones, CellsAZoneCutsOffFollowOptionsUnreachable) {
  // A wall of no-go cells down column 2 leaves r1 alone on the left.
  json request =
      zoned({{{"kind", "no_go"}, {"cells", {{0, 2}, {3, 2}}}}}, json::array({robot_json("r1", 0, 0)}));
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].path, "/map");
  EXPECT_NE(errors[0].message.find("12 free cells cannot be reached"), std::string::npos)
      << errors[0].message;
  // A skip zone over the cut-off part leaves nothing there to cover.
  request["map"]["zones"].push_back({{"kind", "skip"}, {"cells", {{0, 3}, {3, 5}}}});
  EXPECT_TRUE(std::holds_alternative<PlanRequest>(parse_plan_request(request, {})));
  request["map"]["zones"] = {{{"kind", "no_go"}, {"cells", {{0, 2}, {3, 2}}}}};
  request["options"] = {{"unreachable", "ignore"}};
  const ParseResult parsed = parse_plan_request(request, {});
  const Plan plan = gridsweep::plan(accepted(parsed).problem, accepted(parsed).options);
  EXPECT_EQ(plan.metrics.unreachable_cells, 12);
  EXPECT_EQ(plan.metrics.free_cells, 8);
}

TEST(Zones, APolygonHoldsTheCellsWhoseCentresLieInside) {
  // A 4x4 map of 1 m cells from the origin: row 0 is the top (y from 3 to 4).
  json request = {
      {"map",
       {{"occupancy",
         {{"width", 4},
          {"height", 4},
          {"resolution", 1.0},
          {"origin", {0.0, 0.0, 0.0}},
          {"data", std::vector<int>(16, 0)}}},
        {"zones", {{{"kind", "no_go"}, {"polygon", {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.9}, {0.0, 1.9}}}}}}}},
      {"robots", {{{"id", "r1"}, {"position", {{"x", 3.5}, {"y", 3.5}}}}}}};
  const ParseResult parsed = parse_plan_request(request, {});
  const Grid& grid = accepted(parsed).problem.grid();
  // Centres (0.5, 0.5), (1.5, 0.5), (0.5, 1.5), (1.5, 1.5): the bottom-left 2x2.
  EXPECT_EQ(grid.free_count(), 12);
  for (const Cell cell : {Cell{2, 0}, Cell{2, 1}, Cell{3, 0}, Cell{3, 1}}) EXPECT_FALSE(grid.is_free(cell));
  request["map"]["zones"][0]["polygon"] = {{100.0, 100.0}, {101.0, 100.0}, {101.0, 101.0}};
  EXPECT_TRUE(only_field_error(request, "/map/zones/0/polygon",
                               "holds no coverage cell's centre: it lies outside the map or is too thin"));
}

}  // namespace
}  // namespace gridsweep::api::testing
