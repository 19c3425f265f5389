// docs/examples/warehouse-pgm.request.json is made from the map_server pair
// in docs/examples/maps: the request must carry that image and those YAML
// fields, and must still be accepted with its robots where docs/maps.md says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "api/maps/pgm.hpp"
#include "map_files.hpp"

namespace gridsweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExamples = GRIDSWEEP_EXAMPLES_DIR;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The flat "key: value" lines of a map_server YAML file.
std::map<std::string, std::string> yaml_fields(const std::string& text) {
  std::map<std::string, std::string> fields;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) fields[line.substr(0, colon)] = line.substr(colon + 2);
    start = end + 1;
  }
  return fields;
}

TEST(WarehouseExample, CarriesThePgmAndYamlPair) {
  const json request = json::parse(read_bytes(kExamples / "warehouse-pgm.request.json"));
  const json& image = request["map"]["image"];
  auto decoded = api::decode_base64(image["pgm_base64"].get<std::string>());
  ASSERT_TRUE(std::holds_alternative<std::string>(decoded));
  EXPECT_EQ(std::get<std::string>(decoded), read_bytes(kExamples / "maps" / "warehouse.pgm"));
  const auto yaml = yaml_fields(read_bytes(kExamples / "maps" / "warehouse.yaml"));
  EXPECT_EQ(yaml.at("image"), "warehouse.pgm");
  EXPECT_EQ(yaml.at("mode"), image["mode"].get<std::string>());
  EXPECT_EQ(std::stod(yaml.at("resolution")), image["resolution"].get<double>());
  EXPECT_EQ(std::stoi(yaml.at("negate")), image["negate"].get<int>());
  EXPECT_EQ(std::stod(yaml.at("occupied_thresh")), image["occupied_thresh"].get<double>());
  EXPECT_EQ(std::stod(yaml.at("free_thresh")), image["free_thresh"].get<double>());
  EXPECT_EQ(yaml.at("origin"), "[-4.0, -2.4, 0.0]");
  EXPECT_EQ(image["origin"], json({-4.0, -2.4, 0.0}));
}

TEST(WarehouseExample, IsAcceptedWithItsRobotsOnTheirCells) {
  const json request = json::parse(read_bytes(kExamples / "warehouse-pgm.request.json"));
  const auto result = maps_testing::parse(request);
  const auto* plan_request = std::get_if<api::PlanRequest>(&result);
  ASSERT_NE(plan_request, nullptr) << std::get<api::ProblemDetails>(result).detail;
  // 80x48 pixels of 0.1 m under 0.5 m cells: 16 cols and 10 rows, the top
  // row reaching past the map.
  ASSERT_TRUE(plan_request->frame.has_value());
  EXPECT_EQ(plan_request->frame->rows, 10);
  EXPECT_EQ(plan_request->frame->cols, 16);
  EXPECT_EQ(plan_request->frame_id, "warehouse");
  for (int col = 0; col < 16; ++col) EXPECT_FALSE(plan_request->problem.grid().is_free(Cell{0, col}));
  EXPECT_EQ(plan_request->problem.robots()[0].start, (Cell{1, 1}));
  EXPECT_EQ(plan_request->problem.robots()[1].start, (Cell{8, 13}));
  // The unknown corner blocks the cell beside amr-2.
  EXPECT_FALSE(plan_request->problem.grid().is_free(Cell{8, 14}));
  EXPECT_EQ(plan_request->problem.robots()[0].speed, 0.8);
  EXPECT_EQ(plan_request->motion[1].turn_time_s, 2.0);
}

}  // namespace
}  // namespace gridsweep
