// Requests with a map in world units: map.occupancy, coverage cells, robot
// positions snapped to their cell, motion in metres, and one test per
// message a client reads (its JSON Pointer and its sentence).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/world/map_frame.hpp"
#include "map_files.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using maps_testing::only_field_error;
using maps_testing::parse;
using maps_testing::position_robot;
using maps_testing::world_request;
using nlohmann::json;

// OccupancyGrid data from a drawing, top row first: '.' 0, '#' 100,
// '?' -1; data keeps row 0 at the bottom.
json occupancy_data(std::string_view ascii) {
  const std::vector<std::string> lines = testing_support::drawing_rows(ascii);
  json data = json::array();
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    for (char ch : *it) data.push_back(ch == '.' ? 0 : ch == '#' ? 100 : -1);
  }
  return data;
}

// 6x4 pixels of 0.5 m from (-1, -0.5); under 1 m cells it is 2x3 cells:
//   . # .      the occupied pixel blocks [0, 1]
//   # . .      the unknown pixel blocks [1, 0]
constexpr std::string_view kWarehouse = R"(
......
..#...
......
?.....)";

json warehouse_map(double cell_m = 1.0) {
  return {{"occupancy",
           {{"width", 6},
            {"height", 4},
            {"resolution", 0.5},
            {"origin", {-1.0, -0.5, 0.0}},
            {"data", occupancy_data(kWarehouse)}}},
          {"coverage_cell_m", cell_m}};
}

json warehouse_request(json robots) { return world_request(warehouse_map(), std::move(robots)); }
json warehouse_request(std::initializer_list<json> robots) { return world_request(warehouse_map(), robots); }

const api::PlanRequest* accepted(const api::ParseResult& result) {
  const auto* request = std::get_if<api::PlanRequest>(&result);
  if (request == nullptr) ADD_FAILURE() << "refused: " << std::get<api::ProblemDetails>(result).detail;
  return request;
}

// ---- accepted ---------------------------------------------------------------

TEST(WorldRequest, ResamplesTheOccupancyGridAndSetsTheFrame) {
  const auto result = parse(warehouse_request({position_robot("r1", 0.3, 0.2)}));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  const Grid& grid = request->problem.grid();
  ASSERT_EQ(grid.rows(), 2);
  ASSERT_EQ(grid.cols(), 3);
  EXPECT_TRUE(grid.is_free(Cell{0, 0}));
  EXPECT_FALSE(grid.is_free(Cell{0, 1}));
  EXPECT_TRUE(grid.is_free(Cell{0, 2}));
  EXPECT_FALSE(grid.is_free(Cell{1, 0}));
  EXPECT_TRUE(grid.is_free(Cell{1, 1}));
  EXPECT_TRUE(grid.is_free(Cell{1, 2}));
  ASSERT_TRUE(request->frame.has_value());
  EXPECT_EQ(request->frame->rows, 2);
  EXPECT_EQ(request->frame->cols, 3);
  EXPECT_DOUBLE_EQ(request->frame->cell_m, 1.0);
  EXPECT_DOUBLE_EQ(request->frame->origin.x, -1.0);
  EXPECT_DOUBLE_EQ(request->frame->origin.y, -0.5);
  EXPECT_EQ(request->frame_id, "map");
  // (0.3, 0.2) is 1.3 m right of and 0.7 m above the lower-left corner.
  EXPECT_EQ(request->problem.robots()[0].start, (Cell{1, 1}));
  ASSERT_EQ(request->motion.size(), 1u);
  EXPECT_FALSE(request->motion[0].speed_m_per_s.has_value());
  EXPECT_EQ(request->motion[0].turn_time_s, 0.0);
}

TEST(WorldRequest, CoverageCellsDefaultToTheResolution) {
  json map = warehouse_map();
  map.erase("coverage_cell_m");
  const auto result = parse(world_request(map, {position_robot("r1", 0.3, 0.2)}));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  EXPECT_EQ(request->problem.grid().rows(), 4);
  EXPECT_EQ(request->problem.grid().cols(), 6);
  EXPECT_EQ(request->problem.grid().free_count(), 22);
  EXPECT_DOUBLE_EQ(request->frame->cell_m, 0.5);
}

TEST(WorldRequest, UnknownIsFreeWhenAsked) {
  json map = warehouse_map();
  map["unknown_is"] = "free";
  const auto result = parse(world_request(map, {position_robot("r1", -0.5, -0.2)}));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  EXPECT_TRUE(request->problem.grid().is_free(Cell{1, 0}));
  EXPECT_EQ(request->problem.robots()[0].start, (Cell{1, 0}));
}

TEST(WorldRequest, OccupancyValuesFollowTheThresholds) {
  // p = value / 100: above 0.65 occupied, below 0.25 free, else unknown.
  const json values = {24, 25, 65, 66, 100, -1, 0};
  const bool free_by_default[] = {true, false, false, false, false, false, true};
  json map = {
      {"occupancy",
       {{"width", 7}, {"height", 1}, {"resolution", 1.0}, {"origin", {0.0, 0.0, 0.0}}, {"data", values}}},
      {"unknown_is", "obstacle"}};
  const auto result = parse(world_request(map, {position_robot("r1", 6.5, 0.5)}));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  for (int col = 0; col < 7; ++col) {
    EXPECT_EQ(request->problem.grid().is_free(Cell{0, col}), free_by_default[col])
        << "value " << values[static_cast<std::size_t>(col)];
  }
  // Unknown counted free tells unknown from occupied.
  map["unknown_is"] = "free";
  const bool free_when_unknown_is_free[] = {true, true, true, false, false, true, true};
  const auto lenient = parse(world_request(map, {position_robot("r1", 6.5, 0.5)}));
  ASSERT_NE(accepted(lenient), nullptr);
  for (int col = 0; col < 7; ++col) {
    EXPECT_EQ(accepted(lenient)->problem.grid().is_free(Cell{0, col}), free_when_unknown_is_free[col])
        << "value " << values[static_cast<std::size_t>(col)];
  }
  // Thresholds of the request's own.
  map["unknown_is"] = "obstacle";
  map["occupancy"]["occupied_thresh"] = 0.9;
  map["occupancy"]["free_thresh"] = 0.7;
  const bool free_with_thresholds[] = {true, true, true, true, false, false, true};
  const auto own = parse(world_request(map, {position_robot("r1", 6.5, 0.5)}));
  ASSERT_NE(accepted(own), nullptr);
  for (int col = 0; col < 7; ++col) {
    EXPECT_EQ(accepted(own)->problem.grid().is_free(Cell{0, col}), free_with_thresholds[col])
        << "value " << values[static_cast<std::size_t>(col)];
  }
}

TEST(WorldRequest, AStartInCoverageCellsStillWorks) {
  const auto result = parse(warehouse_request({{{"id", "r1"}, {"start", {1, 2}}}}));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  EXPECT_EQ(request->problem.robots()[0].start, (Cell{1, 2}));
}

TEST(WorldRequest, NamesItsFrame) {
  json map = warehouse_map();
  map["frame_id"] = "site-3/map";
  const auto result = parse(world_request(map, {position_robot("r1", 0.3, 0.2)}));
  ASSERT_NE(accepted(result), nullptr);
  EXPECT_EQ(accepted(result)->frame_id, "site-3/map");
}

TEST(WorldRequest, SpeedsInMetresBecomeTheCoreSpeedsWhenEveryRobotGivesOne) {
  json robots = {position_robot("r1", 0.3, 0.2), position_robot("r2", 1.3, 0.2)};
  robots[0]["speed_m_per_s"] = 0.5;
  robots[0]["turn_time_s"] = 2.0;
  robots[1]["speed_m_per_s"] = 1.5;
  const auto result = parse(warehouse_request(robots));
  const auto* request = accepted(result);
  ASSERT_NE(request, nullptr);
  EXPECT_EQ(request->problem.robots()[0].speed, 0.5);
  EXPECT_EQ(request->problem.robots()[1].speed, 1.5);
  ASSERT_EQ(request->motion.size(), 2u);
  EXPECT_EQ(request->motion[0].speed_m_per_s, 0.5);
  EXPECT_EQ(request->motion[0].turn_time_s, 2.0);
  EXPECT_EQ(request->motion[1].speed_m_per_s, 1.5);
  EXPECT_EQ(request->motion[1].turn_time_s, 0.0);
}

TEST(WorldRequest, SpeedsInCellsWinOverSpeedsInMetres) {
  json robots = {position_robot("r1", 0.3, 0.2), position_robot("r2", 1.3, 0.2)};
  robots[0]["speed_m_per_s"] = 0.5;
  robots[1]["speed_m_per_s"] = 1.5;
  robots[1]["speed"] = 3.0;
  const auto result = parse(warehouse_request(robots));
  ASSERT_NE(accepted(result), nullptr);
  EXPECT_EQ(accepted(result)->problem.robots()[0].speed, 1.0);
  EXPECT_EQ(accepted(result)->problem.robots()[1].speed, 3.0);
  EXPECT_EQ(accepted(result)->motion[0].speed_m_per_s, 0.5);
  robots[1].erase("speed");
  robots[1].erase("speed_m_per_s");
  const auto partial = parse(warehouse_request(robots));
  ASSERT_NE(accepted(partial), nullptr);
  EXPECT_EQ(accepted(partial)->problem.robots()[0].speed, 1.0);
  EXPECT_EQ(accepted(partial)->problem.robots()[1].speed, 1.0);
}

TEST(WorldRequest, CellsRequestsCarryNoFrame) {
  const json request = {{"map", {{"rows", 1}, {"cols", 2}, {"cells", json::array({".."})}}},
                        {"robots", json::array({{{"id", "r1"}, {"start", {0, 0}}}})}};
  const auto result = parse(request);
  ASSERT_NE(accepted(result), nullptr);
  EXPECT_FALSE(accepted(result)->frame.has_value());
  EXPECT_EQ(accepted(result)->frame_id, "map");
  EXPECT_EQ(accepted(result)->motion.size(), 1u);
}

// ---- metres -> cell -> metres through a request, origin rotated -------------

TEST(WorldRequest, APositionAtACellCentreRoundTripsUnderARotatedOrigin) {
  json map = warehouse_map(0.5);
  map["occupancy"]["origin"] = {2.0, -3.0, std::numbers::pi / 3};
  map["occupancy"]["data"] = occupancy_data(R"(
......
......
......
......)");
  const MapFrame frame{0.5, {2.0, -3.0, std::numbers::pi / 3}, 4, 6};
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 6; ++col) {
      const Point2D centre = cell_centre(frame, {row, col});
      const auto result = parse(world_request(map, {position_robot("r1", centre.x, centre.y)}));
      const auto* request = accepted(result);
      ASSERT_NE(request, nullptr);
      const Cell start = request->problem.robots()[0].start;
      EXPECT_EQ(start, (Cell{row, col}));
      const Point2D back = cell_centre(*request->frame, start);
      EXPECT_NEAR(back.x, centre.x, 1e-9);
      EXPECT_NEAR(back.y, centre.y, 1e-9);
    }
  }
}

// ---- positions that do not snap ---------------------------------------------

TEST(RobotPosition, OnAnOccupiedCell) {
  EXPECT_TRUE(only_field_error(
      warehouse_request({position_robot("r1", 0.6, 1.2)}), "/robots/0/position",
      "robot 'r1' at (0.6, 1.2) lands on coverage cell [0, 1], which is blocked: a map pixel "
      "under it is occupied"));
}

TEST(RobotPosition, OnAnUnknownCell) {
  EXPECT_TRUE(only_field_error(
      warehouse_request({position_robot("r1", -0.5, -0.2)}), "/robots/0/position",
      "robot 'r1' at (-0.5, -0.2) lands on coverage cell [1, 0], which is blocked: a map pixel "
      "under it is unknown, and map.unknown_is is \"obstacle\""));
}

TEST(RobotPosition, OnAPartialEdgeCell) {
  // 0.8 m cells over the 3 m x 2 m map: 3 rows and 4 cols, the last
  // col and the top row reach past the map.
  EXPECT_TRUE(only_field_error(
      world_request(warehouse_map(0.8), {position_robot("r1", 2.0, 0.0)}), "/robots/0/position",
      "robot 'r1' at (2.0, 0.0) lands on coverage cell [2, 3], which is blocked: it reaches past "
      "the map's edge"));
}

TEST(RobotPosition, OutsideTheMap) {
  EXPECT_TRUE(
      only_field_error(warehouse_request({position_robot("r1", 5.0, 0.0)}), "/robots/0/position",
                       "robot 'r1' at (5.0, 0.0) lands on cell [1, 6], outside the map's 2x3 coverage grid"));
  EXPECT_TRUE(only_field_error(
      warehouse_request({position_robot("r1", -2.0, 3.0)}), "/robots/0/position",
      "robot 'r1' at (-2.0, 3.0) lands on cell [-2, -1], outside the map's 2x3 coverage grid"));
}

TEST(RobotPosition, TwoRobotsInOneCell) {
  EXPECT_TRUE(only_field_error(
      warehouse_request({position_robot("r1", 0.3, 0.2), position_robot("r2", 0.4, 0.1)}),
      "/robots/1/position",
      "robot 'r2' at (0.4, 0.1) snaps to cell [1, 1], where robot 'r1' (/robots/0) starts too; "
      "starts must be distinct"));
}

TEST(RobotPosition, BothStartAndPosition) {
  json robot = position_robot("r1", 0.3, 0.2);
  robot["start"] = {1, 1};
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0",
                               "robot 'r1' gives both start and position; give one of them"));
}

TEST(RobotPosition, NeitherStartNorPosition) {
  EXPECT_TRUE(only_field_error(warehouse_request({{{"id", "r1"}}}), "/robots/0/position",
                               "is required: {x, y} in metres, or start [row, col] of a coverage cell"));
}

TEST(RobotPosition, NotAnObjectOfTwoNumbers) {
  json robot = position_robot("r1", 0.3, 0.2);
  robot["position"] = {0.3, 0.2};
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0/position",
                               "must be {x, y}, in metres in the map frame, got an array of 2 items"));
  robot["position"] = {{"x", "0.3"}, {"y", 0.2}};
  EXPECT_TRUE(only_field_error(
      warehouse_request({robot}), "/robots/0/position/x",
      "must be a number of metres within 1e9 of the frame's origin, got the string \"0.3\""));
  robot["position"] = {{"x", 0.3}};
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0/position/y",
                               "is required: metres along the map frame's y axis"));
  robot["position"] = {{"x", 0.3}, {"y", 0.2}, {"theta", 0.0}};
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0/position/theta",
                               "is not a field of a position, which has x and y"));
}

TEST(RobotPosition, OnlyOnMapsInWorldUnits) {
  const json map = {{"rows", 1}, {"cols", 2}, {"cells", json::array({".."})}};
  json robot = {{"id", "r1"}, {"start", {0, 0}}, {"position", {{"x", 0.5}, {"y", 0.5}}}};
  EXPECT_TRUE(only_field_error({{"map", map}, {"robots", json::array({robot})}}, "/robots/0/position",
                               "is only for maps in world units (map.occupancy or map.image)"));
  robot.erase("position");
  robot["speed_m_per_s"] = 1.0;
  EXPECT_TRUE(only_field_error({{"map", map}, {"robots", json::array({robot})}}, "/robots/0/speed_m_per_s",
                               "is only for maps in world units (map.occupancy or map.image)"));
}

TEST(RobotMotion, RefusesBadSpeedsAndTurnTimes) {
  json robot = position_robot("r1", 0.3, 0.2);
  robot["speed_m_per_s"] = 0;
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0/speed_m_per_s",
                               "must be a number of metres per second from 0.001 to 100, got 0"));
  robot["speed_m_per_s"] = 0.00001;
  EXPECT_TRUE(only_field_error(warehouse_request({robot}), "/robots/0/speed_m_per_s",
                               "must be a number of metres per second from 0.001 to 100, got 1e-05"));
  robot.erase("speed_m_per_s");
  robot["turn_time_s"] = -1.5;
  EXPECT_TRUE(
      only_field_error(warehouse_request({robot}), "/robots/0/turn_time_s",
                       "must be a number of seconds from 0 to 86400 (the time one turn takes), got -1.5"));
}

// ---- the map's own fields -----------------------------------------------------

TEST(WorldMap, OneFormOnly) {
  json map = warehouse_map();
  map["cells"] = {".."};
  EXPECT_TRUE(only_field_error(world_request(map, {position_robot("r1", 0.3, 0.2)}), "/map",
                               "gives cells and occupancy; a map is one of cells, occupancy or image"));
}

TEST(WorldMap, CoverageCellsWithinTheLimit) {
  api::RequestLimits limits;
  limits.max_cells = 5;
  EXPECT_TRUE(only_field_error(
      warehouse_request({position_robot("r1", 0.3, 0.2)}), "/map/coverage_cell_m",
      "makes a coverage grid of 2x3 cells, more than the limit of 5; use larger cells", limits));
  EXPECT_TRUE(only_field_error(world_request(warehouse_map(0.00001), {position_robot("r1", 0.3, 0.2)}),
                               "/map/coverage_cell_m", "must be a number from 0.0001 to 1000.0, got 1e-05"));
}

// A map far smaller than one coverage cell has no cell at all; that is the
// client's to fix, not an internal error.
TEST(WorldMap, AMapSmallerThanACellIsRefused) {
  const json map = {
      {"occupancy",
       {{"width", 1}, {"height", 1}, {"resolution", 0.0001}, {"origin", {0.0, 0.0, 0.0}}, {"data", {0}}}},
      {"coverage_cell_m", 1000.0}};
  EXPECT_TRUE(
      only_field_error(world_request(map, {position_robot("r1", 0.0, 0.0)}), "/map/coverage_cell_m",
                       "makes a coverage grid of 0x0 cells: the whole map spans less than a millionth of one "
                       "cell; use a smaller coverage_cell_m"));
}

TEST(WorldMap, UnknownIsAndFrameId) {
  json map = warehouse_map();
  map["unknown_is"] = "maybe";
  EXPECT_TRUE(only_field_error(world_request(map, {position_robot("r1", 0.3, 0.2)}), "/map/unknown_is",
                               "must be \"obstacle\" or \"free\", got the string \"maybe\""));
  map.erase("unknown_is");
  map["frame_id"] = "my map";
  EXPECT_TRUE(only_field_error(world_request(map, {position_robot("r1", 0.3, 0.2)}), "/map/frame_id",
                               "must be 1 to 100 letters, digits or _ - . / :, got the string \"my map\""));
}

TEST(WorldRequest, TakesAGeoreference) {
  json map = warehouse_map();
  map["georeference"] = {{"latitude", 48.137}, {"longitude", 11.575}, {"heading", 30.5}};
  const auto result = parse(world_request(map, {position_robot("r1", 0.3, 0.2)}));
  ASSERT_NE(accepted(result), nullptr);
  ASSERT_TRUE(accepted(result)->georeference.has_value());
  EXPECT_EQ(accepted(result)->georeference->latitude_deg, 48.137);
  EXPECT_EQ(accepted(result)->georeference->longitude_deg, 11.575);
  EXPECT_EQ(accepted(result)->georeference->heading_deg, 30.5);
  // The heading defaults to 90: +x points east, as in ROS's ENU frames.
  map["georeference"].erase("heading");
  const auto east = parse(world_request(map, {position_robot("r1", 0.3, 0.2)}));
  ASSERT_NE(accepted(east), nullptr);
  EXPECT_EQ(accepted(east)->georeference->heading_deg, 90.0);
  const auto none = parse(warehouse_request({position_robot("r1", 0.3, 0.2)}));
  ASSERT_NE(accepted(none), nullptr);
  EXPECT_FALSE(accepted(none)->georeference.has_value());
}

TEST(WorldMap, GeoreferenceErrorsPointAtTheField) {
  json map = warehouse_map();
  const auto refused = [&map](json georeference, const std::string& path, const std::string& message) {
    map["georeference"] = std::move(georeference);
    return only_field_error(world_request(map, {position_robot("r1", 0.3, 0.2)}), path, message);
  };
  EXPECT_TRUE(refused({{"latitude", 86}, {"longitude", 0}}, "/map/georeference/latitude",
                      "must be a number from -85.0 to 85.0, got 86"));
  EXPECT_TRUE(refused({{"latitude", 10}}, "/map/georeference/longitude", "is required, in degrees"));
  EXPECT_TRUE(refused({{"latitude", 10}, {"longitude", "east"}}, "/map/georeference/longitude",
                      "must be a number from -180.0 to 180.0, got the string \"east\""));
  EXPECT_TRUE(refused({{"latitude", 10}, {"longitude", 0}, {"heading", 400}}, "/map/georeference/heading",
                      "must be a number from -360.0 to 360.0, got 400"));
  EXPECT_TRUE(
      refused(json::array({48.1, 11.5}), "/map/georeference",
              "must be an object {latitude, longitude, heading} in degrees, got an array of 2 items"));
}

TEST(WorldMap, UnreachableCellsNameTheRemedyForAMapInMetres) {
  json request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request.erase("options");
  EXPECT_TRUE(
      only_field_error(request, "/map",
                       "1 free cell cannot be reached from any robot start: [0, 0]; give it a robot, or set "
                       "options.unreachable to \"ignore\""));
}

TEST(OccupancyMap, PixelsWithinTheLimitBeforeTheDataIsRead) {
  api::RequestLimits limits;
  limits.max_map_pixels = 20;
  EXPECT_TRUE(only_field_error(warehouse_request({position_robot("r1", 0.3, 0.2)}), "/map/occupancy",
                               "is 6x4 pixels, more than the limit of 20", limits));
}

TEST(OccupancyMap, DataOfTheRightSizeAndRange) {
  json request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request["map"]["occupancy"]["data"].erase(0);
  EXPECT_TRUE(only_field_error(request, "/map/occupancy/data", "has 23 values, but width * height is 24"));
  request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request["map"]["occupancy"]["data"][3] = 101;
  request["map"]["occupancy"]["data"][7] = "0";
  request["map"]["occupancy"]["data"][8] = -2;
  EXPECT_TRUE(only_field_error(
      request, "/map/occupancy/data/3",
      "must be an integer from -1 (unknown) to 100 (occupied), got 101; 2 later values are out "
      "of range too"));
  request["map"]["occupancy"].erase("data");
  EXPECT_TRUE(
      only_field_error(request, "/map/occupancy/data",
                       "is required: width * height values, row 0 at the bottom, -1 unknown, 0 to 100"));
}

TEST(OccupancyMap, GeometryFields) {
  json request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request["map"]["occupancy"]["origin"] = {0.0, 0.0};
  EXPECT_TRUE(only_field_error(
      request, "/map/occupancy/origin",
      "must be [x, y, yaw]: metres within 1e9 of the frame's origin and a yaw from -2pi to 2pi "
      "radians, got an array of 2 items"));
  request["map"]["occupancy"].erase("origin");
  EXPECT_TRUE(
      only_field_error(request, "/map/occupancy/origin",
                       "is required: [x, y, yaw] of the map's lower-left corner, in metres and radians"));
  request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request["map"]["occupancy"]["resolution"] = 0;
  EXPECT_TRUE(only_field_error(request, "/map/occupancy/resolution",
                               "must be a number from 0.0001 to 1000.0, got 0"));
  request["map"]["occupancy"].erase("width");
  request["map"]["occupancy"]["resolution"] = 0.5;
  EXPECT_TRUE(
      only_field_error(request, "/map/occupancy/width", "is required: the number of pixels in each row"));
}

TEST(OccupancyMap, ThresholdsInOrder) {
  json request = warehouse_request({position_robot("r1", 0.3, 0.2)});
  request["map"]["occupancy"]["free_thresh"] = 0.7;
  EXPECT_TRUE(
      only_field_error(request, "/map/occupancy/free_thresh",
                       "is 0.7, above occupied_thresh (0.65); a pixel cannot be both free and occupied"));
  request["map"]["occupancy"]["free_thresh"] = 1.5;
  EXPECT_TRUE(
      only_field_error(request, "/map/occupancy/free_thresh", "must be a number from 0.0 to 1.0, got 1.5"));
}

TEST(ImageMap, ModeAndNegate) {
  maps_testing::MapYaml yaml;
  json image = yaml.image_json(maps_testing::write_p5({1, 1, 255, {254}}));
  image["mode"] = "binary";
  EXPECT_TRUE(only_field_error(world_request({{"image", image}}, {position_robot("r1", 0.25, 0.25)}),
                               "/map/image/mode",
                               "must be \"trinary\", \"scale\" or \"raw\", got the string \"binary\""));
  image["mode"] = "trinary";
  image["negate"] = 2;
  EXPECT_TRUE(only_field_error(world_request({{"image", image}}, {position_robot("r1", 0.25, 0.25)}),
                               "/map/image/negate", "must be 0, 1, true or false, got 2"));
  image["negate"] = true;
  image["pgm_base64"] = maps_testing::base64(maps_testing::write_p5({1, 1, 255, {0}}));
  const auto result = parse(world_request({{"image", image}}, {position_robot("r1", 0.25, 0.25)}));
  ASSERT_NE(accepted(result), nullptr);
  EXPECT_EQ(accepted(result)->problem.grid().free_count(), 1);
}

}  // namespace
}  // namespace gridsweep
