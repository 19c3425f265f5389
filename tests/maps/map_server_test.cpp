// A map_server PGM + YAML pair made here, sent as map.image, and checked
// cell by cell against the thresholds, for every mode, negate 0 and 1, 8 and
// 16 bit, P5 and P2. The expected state of each pixel value comes from
// integer bounds worked out by hand below, not from the code under test.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "map_files.hpp"

namespace gridsweep {
namespace {

using maps_testing::Image;
using maps_testing::MapYaml;
using nlohmann::json;

enum class Expect { kFree, kOccupied, kUnknown };

const char* name(Expect e) {
  switch (e) {
    case Expect::kFree: return "free";
    case Expect::kOccupied: return "occupied";
    case Expect::kUnknown: return "unknown";
  }
  return "?";
}

// Trinary and scale, worked out from occ = 1 - v / maxval (negate 0) or
// occ = v / maxval (negate 1), occ > occupied_thresh occupied and occ <
// free_thresh free. With negate 0 a pixel is occupied when v <= occupied_at
// and free when v >= free_at; with negate 1 the other way round. E.g. for
// 8 bit: 1 - 89/255 = 0.6510 > 0.65 but 1 - 90/255 = 0.6471.
struct ShadeBounds {
  int maxval;
  double occupied_thresh;
  double free_thresh;
  int negate;
  int occupied_at;
  int free_at;
};

constexpr ShadeBounds kShadeBounds[] = {
    {255, 0.65, 0.25, 0, 89, 192},         // 1 - 192/255 = 0.2471 < 0.25
    {255, 0.65, 0.25, 1, 166, 63},         // 166/255 = 0.6510, 63/255 = 0.2471
    {65535, 0.65, 0.25, 0, 22937, 49152},  // 0.35 * 65535 = 22937.25, 0.75 * 65535 = 49151.25
    {65535, 0.65, 0.25, 1, 42598, 16383},  // 0.65 * 65535 = 42597.75, 0.25 * 65535 = 16383.75
    {99, 0.65, 0.25, 0, 34, 75},           // 0.35 * 99 = 34.65, 0.75 * 99 = 74.25
    {255, 0.9, 0.1, 0, 25, 230},           // 0.1 * 255 = 25.5, 0.9 * 255 = 229.5
};

Expect shade_expectation(int value, int maxval, const MapYaml& yaml) {
  for (const auto& b : kShadeBounds) {
    if (b.maxval != maxval || b.occupied_thresh != yaml.occupied_thresh ||
        b.free_thresh != yaml.free_thresh || b.negate != yaml.negate)
      continue;
    const bool occupied = b.negate == 0 ? value <= b.occupied_at : value >= b.occupied_at;
    const bool free = b.negate == 0 ? value >= b.free_at : value <= b.free_at;
    return occupied ? Expect::kOccupied : free ? Expect::kFree : Expect::kUnknown;
  }
  ADD_FAILURE() << "no hand-made bounds for maxval " << maxval << ", negate " << yaml.negate;
  return Expect::kUnknown;
}

// Raw: the pixel is the OccupancyGrid value k = round(v * 255 / maxval)
// (nav2 ignores negate here), read as p = k / 100 against the thresholds;
// k above 100 is unknown. With 0.65 / 0.25: k <= 24 free, 66..100 occupied
// (65 / 100 is exactly 0.65, not above it).
Expect raw_expectation(int value, int maxval, const MapYaml& yaml) {
  const int k = maxval == 255 ? value : (value + 128) / 257;  // 65535 = 255 * 257
  if (maxval != 255 && maxval != 65535) ADD_FAILURE() << "raw cases use maxval 255 or 65535";
  const bool standard = yaml.occupied_thresh == 0.65 && yaml.free_thresh == 0.25;
  const int free_max = standard ? 24 : 9;
  const int occupied_min = standard ? 66 : 91;
  if (k > 100) return Expect::kUnknown;
  if (k >= occupied_min) return Expect::kOccupied;
  if (k <= free_max) return Expect::kFree;
  return Expect::kUnknown;
}

Expect expectation(int value, int maxval, const MapYaml& yaml) {
  return yaml.mode == "raw" ? raw_expectation(value, maxval, yaml) : shade_expectation(value, maxval, yaml);
}

// Every 8-bit value; for 16 bit, each bound and its neighbour and a sweep.
std::vector<int> test_values(int maxval) {
  std::vector<int> values;
  if (maxval <= 255) {
    for (int v = 0; v <= maxval; ++v) values.push_back(v);
    return values;
  }
  for (int v : {0, 1, 16383, 16384, 22937, 22938, 42597, 42598, 49151, 49152, 65534, 65535})
    values.push_back(v);
  for (int k = 0; k <= 255; ++k) values.push_back(257 * k);
  for (int k = 0; k < 40; ++k) values.push_back(1000 * k + 517);  // bytes that differ, for endianness
  return values;
}

Image image_of(const std::vector<int>& values, int maxval) {
  constexpr int kWidth = 16;
  Image image{kWidth, static_cast<int>((values.size() + kWidth - 1) / kWidth), maxval, {}};
  for (int i = 0; i < image.width * image.height; ++i) {
    image.pixels.push_back(values[static_cast<std::size_t>(i) % values.size()]);
  }
  return image;
}

struct PairCase {
  char format;  // '5' or '2'
  int maxval;
  MapYaml yaml;
};

std::string case_name(const PairCase& c) {
  return std::string("P") + c.format + ", maxval " + std::to_string(c.maxval) + ", mode " + c.yaml.mode +
         ", negate " + std::to_string(c.yaml.negate) + ", thresholds " +
         std::to_string(c.yaml.occupied_thresh) + "/" + std::to_string(c.yaml.free_thresh);
}

// The first pixel the rules call free, where the robot stands.
std::optional<std::size_t> first_free(const Image& image, const MapYaml& yaml) {
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (expectation(image.pixels[i], image.maxval, yaml) == Expect::kFree) return i;
  }
  return std::nullopt;
}

void check_pair(const PairCase& c, bool unknown_is_free) {
  SCOPED_TRACE(case_name(c) + (unknown_is_free ? ", unknown is free" : ", unknown is an obstacle"));
  const Image image = image_of(test_values(c.maxval), c.maxval);
  const std::string pgm = c.format == '5' ? maps_testing::write_p5(image) : maps_testing::write_p2(image);
  const auto robot_pixel = first_free(image, c.yaml);
  ASSERT_TRUE(robot_pixel.has_value());
  const int robot_row = static_cast<int>(*robot_pixel) / image.width;
  const int robot_col = static_cast<int>(*robot_pixel) % image.width;
  // The centre of that pixel: image row 0 is the top, y grows upwards.
  const double x = c.yaml.origin[0] + (robot_col + 0.5) * c.yaml.resolution;
  const double y = c.yaml.origin[1] + (image.height - robot_row - 0.5) * c.yaml.resolution;
  const json map = {{"image", c.yaml.image_json(pgm)}, {"unknown_is", unknown_is_free ? "free" : "obstacle"}};
  const auto result =
      maps_testing::parse(maps_testing::world_request(map, {maps_testing::position_robot("r1", x, y)}));
  const auto* request = std::get_if<api::PlanRequest>(&result);
  ASSERT_NE(request, nullptr) << "refused: " << std::get<api::ProblemDetails>(result).detail;
  const Grid& grid = request->problem.grid();
  ASSERT_EQ(grid.rows(), image.height);
  ASSERT_EQ(grid.cols(), image.width);
  EXPECT_EQ(request->problem.robots()[0].start, (Cell{robot_row, robot_col}));
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const int value = image.pixels[static_cast<std::size_t>(row * image.width + col)];
      const Expect expect = expectation(value, image.maxval, c.yaml);
      const bool free = expect == Expect::kFree || (unknown_is_free && expect == Expect::kUnknown);
      ASSERT_EQ(grid.is_free(Cell{row, col}), free)
          << "cell [" << row << ", " << col << "] has pixel value " << value << ", which the thresholds call "
          << name(expect);
    }
  }
}

std::vector<PairCase> all_cases() {
  std::vector<PairCase> cases;
  for (char format : {'5', '2'}) {
    for (int maxval : {255, 65535}) {
      for (const char* mode : {"trinary", "scale", "raw"}) {
        for (int negate : {0, 1}) {
          MapYaml yaml;
          yaml.mode = mode;
          yaml.negate = negate;
          yaml.origin[0] = -3.0;
          yaml.origin[1] = 2.0;
          cases.push_back({format, maxval, yaml});
        }
      }
    }
    MapYaml odd_maxval;
    cases.push_back({format, 99, odd_maxval});
    MapYaml tight;
    tight.occupied_thresh = 0.9;
    tight.free_thresh = 0.1;
    cases.push_back({format, 255, tight});
    tight.mode = "raw";
    cases.push_back({format, 255, tight});
  }
  return cases;
}

TEST(MapServerPair, EveryCellFollowsTheThresholds) {
  const auto cases = all_cases();
  EXPECT_EQ(cases.size(), 30u);
  for (const auto& c : cases) {
    check_pair(c, false);
    check_pair(c, true);
  }
}

TEST(MapServerPair, TheYamlTextNamesTheSameFields) {
  // The pair as map_server would read it from disk: a reader can compare
  // the request fields with the YAML they come from.
  MapYaml yaml;
  yaml.mode = "scale";
  yaml.negate = 1;
  const std::string text = yaml.text("warehouse.pgm");
  EXPECT_NE(text.find("image: warehouse.pgm\n"), std::string::npos);
  EXPECT_NE(text.find("mode: scale\n"), std::string::npos);
  EXPECT_NE(text.find("negate: 1\n"), std::string::npos);
  const json image = yaml.image_json("P5 1 1 255 x");
  EXPECT_EQ(image["mode"], "scale");
  EXPECT_EQ(image["negate"], 1);
  EXPECT_EQ(image["occupied_thresh"], 0.65);
  EXPECT_EQ(image["free_thresh"], 0.25);
}

TEST(MapServerPair, MapSaversUnknownGreyIsUnknownOnlyBelowItsFreeThreshold) {
  // map_saver writes 254 free, 0 occupied and 205 unknown; 205 has
  // occ = 50 / 255 = 0.19608, so it is unknown under free_thresh 0.196 (what
  // ROS map_saver writes) and free under 0.25, as map_server reads it.
  const Image image{3, 1, 255, {254, 205, 0}};
  MapYaml yaml;
  yaml.resolution = 1.0;
  yaml.free_thresh = 0.196;
  const json robots = json::array({maps_testing::position_robot("r1", 0.5, 0.5)});
  const auto strict = maps_testing::parse(
      maps_testing::world_request({{"image", yaml.image_json(maps_testing::write_p5(image))}}, robots));
  ASSERT_TRUE(std::holds_alternative<api::PlanRequest>(strict));
  EXPECT_FALSE(std::get<api::PlanRequest>(strict).problem.grid().is_free(Cell{0, 1}));
  yaml.free_thresh = 0.25;
  const auto lenient = maps_testing::parse(
      maps_testing::world_request({{"image", yaml.image_json(maps_testing::write_p5(image))}}, robots));
  ASSERT_TRUE(std::holds_alternative<api::PlanRequest>(lenient));
  EXPECT_TRUE(std::get<api::PlanRequest>(lenient).problem.grid().is_free(Cell{0, 1}));
  EXPECT_FALSE(std::get<api::PlanRequest>(lenient).problem.grid().is_free(Cell{0, 2}));
}

TEST(MapServerPair, ImageRowZeroIsTheTopOfTheMap) {
  // A 1x3 image: black (occupied) on top, white (free) below.
  const Image image{1, 3, 255, {0, 254, 254}};
  MapYaml yaml;
  yaml.resolution = 1.0;
  const json map = {{"image", yaml.image_json(maps_testing::write_p5(image))}};
  // y = 0.5 is the bottom pixel, y = 2.5 the top one.
  const auto result =
      maps_testing::parse(maps_testing::world_request(map, {maps_testing::position_robot("r1", 0.5, 0.5)}));
  const auto* request = std::get_if<api::PlanRequest>(&result);
  ASSERT_NE(request, nullptr);
  EXPECT_FALSE(request->problem.grid().is_free(Cell{0, 0}));
  EXPECT_TRUE(request->problem.grid().is_free(Cell{2, 0}));
  EXPECT_EQ(request->problem.robots()[0].start, (Cell{2, 0}));
  EXPECT_TRUE(maps_testing::only_field_error(
      maps_testing::world_request(map, {maps_testing::position_robot("r1", 0.5, 2.5)}), "/robots/0/position",
      "robot 'r1' at (0.5, 2.5) lands on coverage cell [0, 0], which is blocked: a map pixel under it is "
      "occupied"));
}

}  // namespace
}  // namespace gridsweep
