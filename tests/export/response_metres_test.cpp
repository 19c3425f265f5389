// The response of a world-unit map: map_frame, waypoints, lengths and
// durations in metres; a cells map's response gains none of them.
#include <algorithm>

#include "core/metrics.hpp"
#include "core/world/waypoints.hpp"
#include "export_support.hpp"

namespace gridsweep::api::testing {
namespace {

using nlohmann::json;

constexpr std::string_view kRoom = R"(
..........
..........
...##.....
...##.....
..........
)";

PlanRequest room_request() {
  return world_request(kRoom,
                       {{"a", {0, 0}, 0.8, 2.0}, {"b", {4, 9}, 1.25, 0.0}, {"c", {0, 9}, std::nullopt, 3.0}},
                       0.4, {-3.0, 1.5, 0.25}, "floor-2");
}

TEST(ResponseMetres, NamesTheMapFrame) {
  const PlanRequest request = room_request();
  const json response = planned(request);
  const json expected = {{"frame_id", "floor-2"},
                         {"coverage_cell_m", 0.4},
                         {"origin", {-3.0, 1.5, 0.25}},
                         {"rows", 5},
                         {"cols", 10}};
  EXPECT_EQ(response.at("map_frame"), expected);
}

TEST(ResponseMetres, GivesEachRobotItsWaypointsAndLength) {
  const PlanRequest request = room_request();
  const json response = planned(request);
  for (const auto& robot : response["robots"]) {
    const std::vector<Cell> points = turning_points(cells_of(robot["path"]));
    ASSERT_EQ(robot["waypoints"].size(), points.size()) << robot["id"];
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2D centre = cell_centre(*request.frame, points[i]);
      EXPECT_NEAR(robot["waypoints"][i][0].get<double>(), centre.x, 5e-7) << robot["id"] << " " << i;
      EXPECT_NEAR(robot["waypoints"][i][1].get<double>(), centre.y, 5e-7) << robot["id"] << " " << i;
    }
    EXPECT_NEAR(robot["path_length_m"].get<double>(), (robot["length"].get<int>() - 1) * 0.4, 1e-9);
  }
}

TEST(ResponseMetres, EstimatesDurationsOnlyForRobotsWithASpeed) {
  const json response = planned(room_request());
  const json& a = response["robots"][0];
  const json& b = response["robots"][1];
  const json& c = response["robots"][2];
  EXPECT_NEAR(a["estimated_duration_s"].get<double>(),
              a["path_length_m"].get<double>() / 0.8 + a["turns"].get<int>() * 2.0, 1e-3);
  EXPECT_NEAR(b["estimated_duration_s"].get<double>(), b["path_length_m"].get<double>() / 1.25, 1e-3);
  EXPECT_FALSE(c.contains("estimated_duration_s"));
}

TEST(ResponseMetres, AddsMetricsInMetres) {
  const json response = planned(room_request());
  const json& metrics = response["metrics"];
  double longest = 0.0;
  for (const auto& robot : response["robots"])
    longest = std::max(longest, robot["path_length_m"].get<double>());
  EXPECT_DOUBLE_EQ(metrics["makespan_m"].get<double>(), longest);
  EXPECT_NEAR(metrics["lower_bound_m"].get<double>(), (metrics["lower_bound"].get<int>() - 1) * 0.4, 1e-9);
  EXPECT_NEAR(metrics["area_m2"].get<double>(), metrics["free_cells"].get<int>() * 0.16, 1e-9);
}

TEST(ResponseMetres, LeavesACellsMapResponseAsItWas) {
  PlanRequest request = room_request();
  request.frame.reset();
  const json response = planned(request);
  EXPECT_FALSE(response.contains("map_frame"));
  for (const char* key : {"makespan_m", "lower_bound_m", "area_m2"})
    EXPECT_FALSE(response["metrics"].contains(key));
  for (const auto& robot : response["robots"]) {
    for (const char* key : {"waypoints", "path_length_m", "estimated_duration_s"}) {
      EXPECT_FALSE(robot.contains(key)) << key;
    }
  }
}

TEST(ResponseMetres, RoundsToTheMicrometreWithoutNegativeZero) {
  // An origin that puts a cell centre a hair below zero.
  const PlanRequest request =
      world_request(".....\n.....\n", {{"a", {1, 0}}}, 0.1, {-0.05 - 1e-9, -0.05, 0.0});
  const json response = planned(request);
  const std::string text = response["robots"][0]["waypoints"].dump();
  EXPECT_EQ(text.find("-0.0,"), std::string::npos) << text;
  EXPECT_EQ(response["robots"][0]["waypoints"][0], json::array({0.0, 0.0})) << text;
}

}  // namespace
}  // namespace gridsweep::api::testing
