// Each fleet export checked against its format's fields, on every test map
// and a rotated frame; plus the query parameters and broken documents.
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "api/export/export.hpp"
#include "export_support.hpp"
#include "geometry_checks.hpp"

namespace gridsweep::api::testing {
namespace {

using nlohmann::json;

constexpr double kMaxTheta = 3.14159265359;  // VDA 5050 2.0 nodePosition.theta

json rendered_json(const json& response, ExportFormat format, std::optional<int> max_nodes = std::nullopt) {
  auto rendered = render_export(response, {format, max_nodes});
  if (auto* problem = std::get_if<ProblemDetails>(&rendered)) {
    ADD_FAILURE() << to_json(*problem).dump();
    return json();
  }
  return json::parse(std::get<Export>(rendered).body);
}

// Responses on every test map, in a frame shifted and turned by 30 degrees.
std::vector<json> sample_responses() {
  std::vector<json> responses;
  unsigned seed = 1;
  for (const auto ascii : test_maps()) {
    for (int robots : {1, 3}) {
      const auto request = world_request(ascii, seeded_robots(ascii, robots, seed++), 0.35,
                                         {-4.0, 2.5, std::numbers::pi / 6}, "hall");
      responses.push_back(planned(request, "plan" + std::to_string(seed)));
    }
  }
  return responses;
}

const std::vector<json>& responses() {
  static const std::vector<json> all = sample_responses();
  return all;
}

// A member by value: a range-for over a member of a temporary would read
// it after the temporary is gone.
json member(const json& document, const char* key) { return document.at(key); }

double yaw_between(const json& from, const json& to) {
  return std::atan2(to[1].get<double>() - from[1].get<double>(), to[0].get<double>() - from[0].get<double>());
}

double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); }

// ---- VDA 5050 ------------------------------------------------------------

void expect_order_fields(const json& order) {
  for (const char* key : {"headerId", "timestamp", "version", "manufacturer", "serialNumber", "orderId",
                          "orderUpdateId", "nodes", "edges"}) {
    EXPECT_TRUE(order.contains(key)) << key;
  }
  EXPECT_TRUE(order["headerId"].is_number_integer());
  EXPECT_TRUE(order["timestamp"].is_string());
  EXPECT_EQ(order["version"], "2.0.0");
  EXPECT_TRUE(order["manufacturer"].is_string());
  EXPECT_EQ(order["orderUpdateId"], 0);
  for (const auto& node : order["nodes"]) {
    for (const char* key : {"nodeId", "sequenceId", "released", "actions", "nodePosition"})
      EXPECT_TRUE(node.contains(key)) << key;
    EXPECT_TRUE(node["actions"].is_array());
    for (const char* key : {"x", "y", "theta", "mapId"})
      EXPECT_TRUE(node["nodePosition"].contains(key)) << key;
  }
  for (const auto& edge : order["edges"]) {
    for (const char* key : {"edgeId", "sequenceId", "released", "startNodeId", "endNodeId", "actions"})
      EXPECT_TRUE(edge.contains(key)) << key;
  }
}

TEST(Vda5050, OneOrderARobotWithEveryRequiredField) {
  for (const json& response : responses()) {
    const json orders = rendered_json(response, ExportFormat::kVda5050)["orders"];
    ASSERT_EQ(orders.size(), response["robots"].size());
    for (std::size_t r = 0; r < orders.size(); ++r) {
      const json& robot = response["robots"][r];
      expect_order_fields(orders[r]);
      EXPECT_EQ(orders[r]["serialNumber"], robot["id"]);
      EXPECT_EQ(orders[r]["orderId"],
                response["id"].get<std::string>() + ":" + robot["id"].get<std::string>());
    }
  }
}

TEST(Vda5050, NodesAreTheWaypointsWithTheHeadingOfTheirLeavingEdge) {
  for (const json& response : responses()) {
    const json orders = rendered_json(response, ExportFormat::kVda5050)["orders"];
    for (std::size_t r = 0; r < orders.size(); ++r) {
      const json& waypoints = response["robots"][r]["waypoints"];
      const json& nodes = orders[r]["nodes"];
      ASSERT_EQ(nodes.size(), waypoints.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const json& position = nodes[i]["nodePosition"];
        EXPECT_EQ(position["x"], waypoints[i][0]);
        EXPECT_EQ(position["y"], waypoints[i][1]);
        EXPECT_EQ(position["mapId"], "hall");
        const double theta = position["theta"].get<double>();
        EXPECT_LE(std::abs(theta), kMaxTheta);
        if (nodes.size() == 1) continue;
        const std::size_t from = i + 1 < nodes.size() ? i : i - 1;
        EXPECT_LT(angle_gap(theta, yaw_between(waypoints[from], waypoints[from + 1])), 1e-5)
            << "robot " << r << " node " << i;
      }
    }
  }
}

TEST(Vda5050, SequenceIdsAlternateNodeEdgeAndEdgesJoinTheirNeighbours) {
  for (const json& response : responses()) {
    for (const json& order : member(rendered_json(response, ExportFormat::kVda5050), "orders")) {
      const json& nodes = order["nodes"];
      const json& edges = order["edges"];
      ASSERT_EQ(edges.size() + 1, nodes.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(nodes[i]["sequenceId"], 2 * i);
      for (std::size_t i = 0; i < edges.size(); ++i) {
        EXPECT_EQ(edges[i]["sequenceId"], 2 * i + 1);
        EXPECT_EQ(edges[i]["startNodeId"], nodes[i]["nodeId"]);
        EXPECT_EQ(edges[i]["endNodeId"], nodes[i + 1]["nodeId"]);
        const double dx =
            nodes[i + 1]["nodePosition"]["x"].get<double>() - nodes[i]["nodePosition"]["x"].get<double>();
        const double dy =
            nodes[i + 1]["nodePosition"]["y"].get<double>() - nodes[i]["nodePosition"]["y"].get<double>();
        EXPECT_NEAR(edges[i]["length"].get<double>(), std::hypot(dx, dy), 1e-5);
      }
      std::set<std::string> ids;
      for (const auto& node : nodes) EXPECT_TRUE(ids.insert(node["nodeId"]).second) << node["nodeId"];
      for (const auto& edge : edges) EXPECT_TRUE(ids.insert(edge["edgeId"]).second) << edge["edgeId"];
    }
  }
}

TEST(Vda5050, ReleasesEverythingWithoutMaxNodes) {
  for (const json& response : responses()) {
    for (const json& order : member(rendered_json(response, ExportFormat::kVda5050), "orders")) {
      for (const auto& node : order["nodes"]) EXPECT_EQ(node["released"], true);
      for (const auto& edge : order["edges"]) EXPECT_EQ(edge["released"], true);
    }
  }
}

TEST(Vda5050, MaxNodesSplitsEachOrderIntoBaseAndHorizon) {
  for (const json& response : responses()) {
    for (int max_nodes : {1, 2, 3, 5, 1000}) {
      for (const json& order : member(rendered_json(response, ExportFormat::kVda5050, max_nodes), "orders")) {
        const json& nodes = order["nodes"];
        const std::size_t base = std::min(nodes.size(), static_cast<std::size_t>(max_nodes));
        for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(nodes[i]["released"], i < base) << i;
        // An edge is in the base only when both its nodes are.
        for (std::size_t i = 0; i < order["edges"].size(); ++i)
          EXPECT_EQ(order["edges"][i]["released"], i + 1 < base) << i;
      }
    }
  }
}

// ---- nav_msgs/Path -------------------------------------------------------

TEST(NavPath, PosesAreTheWaypointsWithUnitQuaternionsOfTheirHeading) {
  for (const json& response : responses()) {
    const json paths = rendered_json(response, ExportFormat::kNavPath)["paths"];
    ASSERT_EQ(paths.size(), response["robots"].size());
    for (std::size_t r = 0; r < paths.size(); ++r) {
      const json& waypoints = response["robots"][r]["waypoints"];
      EXPECT_EQ(paths[r]["robot_id"], response["robots"][r]["id"]);
      const json& path = paths[r]["path"];
      EXPECT_EQ(path["header"]["frame_id"], "hall");
      ASSERT_EQ(path["poses"].size(), waypoints.size());
      for (std::size_t i = 0; i < waypoints.size(); ++i) {
        const json& pose = path["poses"][i];
        EXPECT_EQ(pose["header"]["frame_id"], "hall");
        EXPECT_EQ(pose["pose"]["position"]["x"], waypoints[i][0]);
        EXPECT_EQ(pose["pose"]["position"]["y"], waypoints[i][1]);
        EXPECT_EQ(pose["pose"]["position"]["z"], 0.0);
        const json& q = pose["pose"]["orientation"];
        const double x = q["x"].get<double>(), y = q["y"].get<double>();
        const double z = q["z"].get<double>(), w = q["w"].get<double>();
        EXPECT_NEAR(x * x + y * y + z * z + w * w, 1.0, 1e-8);
        EXPECT_EQ(x, 0.0);
        EXPECT_EQ(y, 0.0);
        if (waypoints.size() == 1) continue;
        const std::size_t from = i + 1 < waypoints.size() ? i : i - 1;
        EXPECT_LT(angle_gap(2.0 * std::atan2(z, w), yaw_between(waypoints[from], waypoints[from + 1])), 1e-5);
      }
    }
  }
}

// ---- GeoJSON -------------------------------------------------------------

TEST(GeoJson, SubAreasCoverExactlyTheirCells) {
  for (const json& response : responses()) {
    const json collection = rendered_json(response, ExportFormat::kGeoJson);
    EXPECT_EQ(collection["type"], "FeatureCollection");
    EXPECT_EQ(collection["map_frame"]["frame_id"], "hall");
    const json& frame_json = response["map_frame"];
    const MapFrame frame{frame_json["coverage_cell_m"].get<double>(),
                         {frame_json["origin"][0].get<double>(), frame_json["origin"][1].get<double>(),
                          frame_json["origin"][2].get<double>()},
                         frame_json["rows"].get<int>(),
                         frame_json["cols"].get<int>()};
    std::vector<std::vector<Polygon2D>> areas;
    for (const auto& feature : collection["features"]) {
      if (feature["properties"]["kind"] != "sub_area") continue;
      EXPECT_EQ(feature["geometry"]["type"], "MultiPolygon");
      EXPECT_EQ(feature["properties"]["robot_index"], areas.size());
      EXPECT_EQ(feature["properties"]["robot_id"], response["robots"][areas.size()]["id"]);
      areas.push_back(polygons_of(feature["geometry"]["coordinates"]));
      EXPECT_TRUE(well_formed(areas.back()));
    }
    ASSERT_EQ(areas.size(), response["robots"].size());
    const double cell_area = frame.cell_m * frame.cell_m;
    for (std::size_t r = 0; r < areas.size(); ++r) {
      EXPECT_NEAR(polygons_area(areas[r]), response["robots"][r]["area_cells"].get<int>() * cell_area, 1e-4);
    }
    for (int row = 0; row < frame.rows; ++row) {
      for (int col = 0; col < frame.cols; ++col) {
        const int owner = response["assignment"][row][col].get<int>();
        const Point2D centre = cell_centre(frame, {row, col});
        for (std::size_t r = 0; r < areas.size(); ++r) {
          EXPECT_EQ(covering_count(areas[r], centre), owner == static_cast<int>(r) ? 1 : 0)
              << "cell [" << row << ", " << col << "] and robot " << r;
        }
      }
    }
  }
}

TEST(GeoJson, PathsAreLineStringsThroughTheWaypoints) {
  for (const json& response : responses()) {
    std::size_t r = 0;
    for (const auto& feature : member(rendered_json(response, ExportFormat::kGeoJson), "features")) {
      if (feature["properties"]["kind"] != "path") continue;
      const json& robot = response["robots"][r];
      EXPECT_EQ(feature["properties"]["robot_id"], robot["id"]);
      EXPECT_EQ(feature["properties"]["robot_index"], r);
      EXPECT_EQ(feature["geometry"]["type"], "LineString");
      const json& coordinates = feature["geometry"]["coordinates"];
      EXPECT_GE(coordinates.size(), 2u);
      if (robot["waypoints"].size() > 1) {
        EXPECT_EQ(coordinates, robot["waypoints"]);
      }
      ++r;
    }
    EXPECT_EQ(r, response["robots"].size());
  }
}

TEST(GeoJson, SaysItsCoordinatesAreMapFrameMetresWithoutAGeoreference) {
  for (const json& response : responses()) {
    const json collection = rendered_json(response, ExportFormat::kGeoJson);
    EXPECT_EQ(collection["coordinates_in"], "map_frame_m");
    EXPECT_EQ(collection["map_frame"]["units"], "m");
    EXPECT_FALSE(collection["map_frame"].contains("georeference"));
  }
}

// Every position of a collection, in document order.
std::vector<json> positions_of(const json& collection) {
  std::vector<json> all;
  const auto add = [&all](const json& list) {
    for (const json& position : list) all.push_back(position);
  };
  for (const json& feature : collection["features"]) {
    const json& geometry = feature["geometry"];
    if (geometry["type"] == "LineString") add(geometry["coordinates"]);
    for (const json& polygon : geometry["type"] == "MultiPolygon" ? geometry["coordinates"] : json::array()) {
      for (const json& ring : polygon) add(ring);
    }
  }
  return all;
}

struct DegreeLengths {
  double latitude;
  double longitude;
  double heading;
  double m_per_degree_north;  ///< published lengths of a degree on WGS 84
  double m_per_degree_east;
};

// With a georeference every position is [lon, lat]: checked against the
// published lengths of a degree of latitude and longitude (a plant-sized
// map, so the tangent plane is exact to their digits), with +x east
// (heading 90) on the equator and +x north (heading 0) at 45 degrees.
TEST(GeoJson, WritesWgs84LongitudeAndLatitudeWithAGeoreference) {
  for (const DegreeLengths& place : {DegreeLengths{0.0, 11.0, 90.0, 110574.2727, 111319.4908},
                                     DegreeLengths{45.0, -73.5, 0.0, 111132.0, 78847.0}}) {
    for (const json& response : responses()) {
      json georeferenced = response;
      georeferenced["map_frame"]["georeference"] = {
          {"latitude", place.latitude}, {"longitude", place.longitude}, {"heading", place.heading}};
      const json wgs84 = rendered_json(georeferenced, ExportFormat::kGeoJson);
      EXPECT_EQ(wgs84["coordinates_in"], "wgs84_lon_lat_deg");
      EXPECT_EQ(wgs84["map_frame"]["georeference"], georeferenced["map_frame"]["georeference"]);
      const std::vector<json> metres = positions_of(rendered_json(response, ExportFormat::kGeoJson));
      const std::vector<json> degrees = positions_of(wgs84);
      ASSERT_EQ(metres.size(), degrees.size());
      for (std::size_t i = 0; i < metres.size(); ++i) {
        const double x = metres[i][0].get<double>();
        const double y = metres[i][1].get<double>();
        const double east = place.heading == 90.0 ? x : -y;
        const double north = place.heading == 90.0 ? y : x;
        // 1e-5 of the offset: the published lengths' own digits.
        EXPECT_NEAR(degrees[i][0].get<double>(), place.longitude + east / place.m_per_degree_east,
                    1e-5 * std::abs(east) / place.m_per_degree_east + 1e-9);
        EXPECT_NEAR(degrees[i][1].get<double>(), place.latitude + north / place.m_per_degree_north,
                    1e-5 * std::abs(north) / place.m_per_degree_north + 1e-9);
      }
    }
  }
}

TEST(ExportDocument, RefusesAGeoreferenceOutOfRange) {
  json response = responses().front();
  response["map_frame"]["georeference"] = {{"latitude", 91}, {"longitude", 0}, {"heading", 0}};
  auto rendered = render_export(response, {ExportFormat::kGeoJson, std::nullopt});
  const auto* problem = std::get_if<ProblemDetails>(&rendered);
  ASSERT_NE(problem, nullptr);
  ASSERT_EQ(problem->errors.size(), 1u);
  EXPECT_EQ(problem->errors[0].path, "/map_frame/georeference/latitude");
}

// ---- CSV -----------------------------------------------------------------

// RFC 4180 fields of one line; enough for what the export writes.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  return fields;
}

TEST(Csv, ParsesBackToTheWaypoints) {
  for (json response : responses()) {
    response["robots"][0]["id"] = "left, \"north\" wing";
    auto rendered = render_export(response, {ExportFormat::kCsv, std::nullopt});
    ASSERT_TRUE(std::holds_alternative<Export>(rendered));
    EXPECT_EQ(std::get<Export>(rendered).content_type.rfind("text/csv", 0), 0u);
    std::istringstream lines(std::get<Export>(rendered).body);
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line, "robot,seq,x,y");
    std::size_t r = 0;
    std::size_t seq = 0;
    while (std::getline(lines, line)) {
      const auto fields = csv_fields(line);
      ASSERT_EQ(fields.size(), 4u) << line;
      while (r < response["robots"].size() && seq == response["robots"][r]["waypoints"].size()) {
        ++r;
        seq = 0;
      }
      ASSERT_LT(r, response["robots"].size()) << "more rows than waypoints";
      const json& robot = response["robots"][r];
      EXPECT_EQ(fields[0], robot["id"].get<std::string>());
      EXPECT_EQ(fields[1], std::to_string(seq));
      EXPECT_EQ(std::stod(fields[2]), robot["waypoints"][seq][0].get<double>());
      EXPECT_EQ(std::stod(fields[3]), robot["waypoints"][seq][1].get<double>());
      ++seq;
    }
    EXPECT_EQ(r + 1, response["robots"].size());
    EXPECT_EQ(seq, response["robots"][r]["waypoints"].size());
  }
}

TEST(Csv, IdsASpreadsheetWouldRunAsFormulasAreWrittenAsText) {
  json response = responses().front();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"=HYPERLINK(\"http://x\")", "'=HYPERLINK(\"http://x\")"},
      {"+1", "'+1"},
      {"-r2", "'-r2"},
      {"@sum", "'@sum"},
      {"\tr3", "'\tr3"},
      {"r4=ok", "r4=ok"}};
  for (const auto& [id, written] : cases) {
    response["robots"][0]["id"] = id;
    auto rendered = render_export(response, {ExportFormat::kCsv, std::nullopt});
    ASSERT_TRUE(std::holds_alternative<Export>(rendered));
    std::istringstream lines(std::get<Export>(rendered).body);
    std::string line;
    std::getline(lines, line);
    std::getline(lines, line);
    const auto fields = csv_fields(line);
    ASSERT_EQ(fields.size(), 4u) << line;
    EXPECT_EQ(fields[0], written) << line;
    if (written != id) {
      EXPECT_EQ(line.rfind("\"'", 0), 0u) << "quoted, so the apostrophe is part of the field: " << line;
    }
  }
}

// ---- a cells map: the unit frame ----------------------------------------

TEST(UnitFrame, PlacesCellsOfACellsMapAtTheirCentresInOneMetreCells) {
  PlanRequest request = world_request(test_maps()[1], {{"a", {0, 0}}, {"b", {5, 9}}}, 1.0, {});
  request.frame.reset();
  const json response = planned(request);
  ASSERT_FALSE(response.contains("map_frame"));
  const json orders = rendered_json(response, ExportFormat::kVda5050)["orders"];
  const int rows = static_cast<int>(response["assignment"].size());
  for (std::size_t r = 0; r < orders.size(); ++r) {
    const std::vector<Cell> path = cells_of(response["robots"][r]["path"]);
    const json& first = orders[r]["nodes"][0]["nodePosition"];
    EXPECT_EQ(first["x"], path.front().col + 0.5);
    EXPECT_EQ(first["y"], rows - path.front().row - 0.5);
    EXPECT_EQ(first["mapId"], "map");
    EXPECT_EQ(orders[r]["orderId"], response["robots"][r]["id"]) << "no plan id: the robot id alone";
  }
  const json collection = rendered_json(response, ExportFormat::kGeoJson);
  EXPECT_EQ(collection["map_frame"]["coverage_cell_m"], 1.0);
  EXPECT_EQ(collection["map_frame"]["origin"], json::array({0.0, 0.0, 0.0}));
}

TEST(UnitFrame, LoneCellRobotGetsOneNodeFacingTheMapAxis) {
  const auto request = world_request("..#\n###\n", {{"a", {0, 0}}, {"b", {0, 1}}}, 2.0, {0.0, 0.0, 0.3});
  const json response = planned(request);
  for (const json& order : member(rendered_json(response, ExportFormat::kVda5050), "orders")) {
    ASSERT_EQ(order["nodes"].size(), 1u);
    EXPECT_TRUE(order["edges"].empty());
    EXPECT_NEAR(order["nodes"][0]["nodePosition"]["theta"].get<double>(), 0.3, 1e-9);
  }
  for (const auto& feature : member(rendered_json(response, ExportFormat::kGeoJson), "features")) {
    if (feature["geometry"]["type"] == "LineString") {
      EXPECT_EQ(feature["geometry"]["coordinates"].size(), 2u);
    }
  }
}

// ---- the query and broken documents -------------------------------------

FieldError query_fault(const std::optional<std::string>& format,
                       const std::optional<std::string>& max_nodes) {
  auto parsed = parse_export_query(format, max_nodes);
  const auto* problem = std::get_if<ProblemDetails>(&parsed);
  if (!problem) {
    ADD_FAILURE() << "accepted";
    return {};
  }
  EXPECT_EQ(problem->code, ErrorCode::kBadRequest);
  EXPECT_EQ(problem->status(), 400);
  EXPECT_EQ(problem->errors.size(), 1u);
  return problem->errors.empty() ? FieldError{} : problem->errors.front();
}

TEST(ExportQuery, AcceptsEachFormatAndAMaxNodesForVda5050) {
  for (const char* name : {"vda5050", "nav_path", "geojson", "csv"}) {
    auto parsed = parse_export_query(std::string(name), std::nullopt);
    ASSERT_TRUE(std::holds_alternative<ExportQuery>(parsed)) << name;
    EXPECT_EQ(to_string(std::get<ExportQuery>(parsed).format), name);
  }
  auto parsed = parse_export_query(std::string("vda5050"), std::string("12"));
  ASSERT_TRUE(std::holds_alternative<ExportQuery>(parsed));
  EXPECT_EQ(std::get<ExportQuery>(parsed).max_nodes, 12);
}

TEST(ExportQuery, NeedsAFormat) {
  const FieldError fault = query_fault(std::nullopt, std::nullopt);
  EXPECT_EQ(fault.path, "/query/format");
  EXPECT_EQ(fault.message, "is required: one of vda5050, nav_path, geojson, csv");
}

TEST(ExportQuery, NamesAnUnknownFormatPrintably) {
  const FieldError fault = query_fault(std::string("xml\n\xff"), std::nullopt);
  EXPECT_EQ(fault.path, "/query/format");
  EXPECT_EQ(fault.message, "must be one of vda5050, nav_path, geojson, csv, got 'xml\?\?'");
}

TEST(ExportQuery, RefusesMaxNodesThatIsNotAPositiveInteger) {
  for (const char* text : {"0", "-3", "abc", "2.5", "", "99999999999"}) {
    const FieldError fault = query_fault(std::string("vda5050"), std::string(text));
    EXPECT_EQ(fault.path, "/query/max_nodes") << text;
    EXPECT_EQ(fault.message, "must be an integer in [1, 2147483647], got '" + std::string(text) + "'");
  }
}

TEST(ExportQuery, TakesAManufacturerThatCanBeAnMqttTopicLevel) {
  auto parsed = parse_export_query(std::string("vda5050"), std::nullopt, std::string("Acme Robotics GmbH"));
  ASSERT_TRUE(std::holds_alternative<ExportQuery>(parsed));
  EXPECT_EQ(std::get<ExportQuery>(parsed).manufacturer, "Acme Robotics GmbH");
  EXPECT_EQ(std::get<ExportQuery>(parse_export_query(std::string("vda5050"), std::nullopt)).manufacturer, "");
  for (const std::string& bad :
       std::vector<std::string>{"", "a/b", "a+", "#", "a\tb", std::string(101, 'm')}) {
    auto refused = parse_export_query(std::string("vda5050"), std::nullopt, bad);
    const auto* problem = std::get_if<ProblemDetails>(&refused);
    ASSERT_NE(problem, nullptr) << bad;
    ASSERT_EQ(problem->errors.size(), 1u);
    EXPECT_EQ(problem->errors[0].path, "/query/manufacturer") << bad;
  }
}

TEST(Vda5050, TimestampIsIso8601UtcToTheMillisecond) {
  using std::chrono::system_clock;
  EXPECT_EQ(iso8601_utc(system_clock::time_point{}), "1970-01-01T00:00:00.000Z");
  // 2024-02-29 (a leap day) 23:59:59.999
  const auto leap = system_clock::time_point(std::chrono::milliseconds(1709251199999));
  EXPECT_EQ(iso8601_utc(leap), "2024-02-29T23:59:59.999Z");
  const json response = planned(world_request(test_maps()[0], {{"a", {0, 0}}}, 0.5, {}));
  ExportQuery query{ExportFormat::kVda5050, std::nullopt};
  query.rendered_at = leap + std::chrono::microseconds(700);  // below a millisecond: cut, not rounded
  query.manufacturer = "acme";
  const json orders = json::parse(std::get<Export>(render_export(response, query)).body)["orders"];
  for (const json& order : orders) {
    EXPECT_EQ(order["timestamp"], "2024-02-29T23:59:59.999Z");
    EXPECT_EQ(order["manufacturer"], "acme");
  }
}

TEST(ExportQuery, ChecksMaxNodesForOtherFormatsWhichIgnoreIt) {
  auto parsed = parse_export_query(std::string("csv"), std::string("4"));
  ASSERT_TRUE(std::holds_alternative<ExportQuery>(parsed));
  const json response = planned(world_request(test_maps()[0], {{"a", {0, 0}}}, 0.5, {}));
  auto with = render_export(response, std::get<ExportQuery>(parsed));
  auto without = render_export(response, {ExportFormat::kCsv, std::nullopt});
  EXPECT_EQ(std::get<Export>(with).body, std::get<Export>(without).body);
  EXPECT_EQ(query_fault(std::string("geojson"), std::string("x")).path, "/query/max_nodes");
}

FieldError document_fault(const json& document) {
  auto rendered = render_export(document, {ExportFormat::kCsv, std::nullopt});
  const auto* problem = std::get_if<ProblemDetails>(&rendered);
  if (!problem || problem->errors.empty()) {
    ADD_FAILURE() << "rendered";
    return {};
  }
  EXPECT_EQ(problem->code, ErrorCode::kInvalidRequest);
  return problem->errors.front();
}

TEST(ExportDocument, NamesWhereABrokenDocumentIsBroken) {
  const json good = planned(world_request(test_maps()[0], {{"a", {0, 0}}, {"b", {3, 7}}}, 0.5, {}));
  ASSERT_TRUE(std::holds_alternative<Export>(render_export(good, {ExportFormat::kCsv, std::nullopt})));
  struct Case {
    json::json_pointer where;
    json value;
    std::string path;
    std::string message;
  };
  const std::vector<Case> cases = {
      {json::json_pointer("/robots"), json::array(), "/robots", "must be a non-empty array"},
      {json::json_pointer("/assignment/1"), json::array({0}), "/assignment/1", "must hold 8 cells"},
      {json::json_pointer("/assignment/0/0"), 2, "/assignment/0/0", "must be -1 or a robot index below 2"},
      {json::json_pointer("/map_frame/coverage_cell_m"), 0, "/map_frame/coverage_cell_m",
       "must be a number > 0"},
      {json::json_pointer("/map_frame/origin"), json::array({1, 2}), "/map_frame/origin",
       "must be [x, y, yaw], three numbers"},
      {json::json_pointer("/map_frame/rows"), 5, "/map_frame/rows", "must be 4, as the assignment"},
      {json::json_pointer("/robots/1/path/0"), json::array({9, 0}), "/robots/1/path/0",
       "must lie inside the 4x8 map"},
      {json::json_pointer("/robots/0/path/1"), json::array({3, 3}), "/robots/0/path/1",
       "must be a 4-neighbour of the cell before it"},
      {json::json_pointer("/id"), 7, "/id", "must be a string"},
  };
  for (const Case& broken : cases) {
    json document = good;
    document[broken.where] = broken.value;
    const FieldError fault = document_fault(document);
    EXPECT_EQ(fault.path, broken.path);
    EXPECT_EQ(fault.message, broken.message) << broken.path;
  }
  EXPECT_EQ(document_fault(json::array()).path, "");
}

// Whatever a document holds, rendering gives an export or a problem, never
// an exception or a crash: seeded random values at random places of a good
// document, in every format.
TEST(ExportDocument, SurvivesSeededRandomDamage) {
  const json good =
      planned(world_request(test_maps()[2], seeded_robots(test_maps()[2], 3, 5u), 0.5, {}), "p");
  const std::vector<json> values = {
      json(),        json(-1),       json(1e308),         json(-0.0),         json("x"),
      json::array(), json::object(), json::array({1, 2}), json(4294967296LL), json(true)};
  std::vector<json::json_pointer> places;
  const json flat = good.flatten();
  for (const auto& item : flat.items()) places.emplace_back(item.key());
  std::mt19937 engine(77);
  int problems = 0;
  for (int trial = 0; trial < 400; ++trial) {
    json document = good;
    for (int hits = 1 + static_cast<int>(engine() % 3); hits > 0; --hits) {
      json::json_pointer where = places[engine() % places.size()];
      if (engine() % 2 == 0 && !where.empty()) where = where.parent_pointer();
      const json& value = values[engine() % values.size()];
      try {
        document[where] = value;
      } catch (const json::exception&) {
        // An earlier hit changed the shape above this place; skip it.
      }
    }
    for (ExportFormat format :
         {ExportFormat::kVda5050, ExportFormat::kNavPath, ExportFormat::kGeoJson, ExportFormat::kCsv}) {
      std::variant<Export, ProblemDetails> rendered;
      ASSERT_NO_THROW(rendered = render_export(document, {format, 2})) << document.dump().substr(0, 300);
      if (const auto* problem = std::get_if<ProblemDetails>(&rendered)) {
        ASSERT_EQ(problem->errors.size(), 1u);
        ++problems;
      }
    }
  }
  EXPECT_GT(problems, 0) << "the damage never reached a checked field";
}

}  // namespace
}  // namespace gridsweep::api::testing
