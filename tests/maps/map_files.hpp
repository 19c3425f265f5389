#pragma once

// Robot map files written by the tests themselves: PGM images (P5 and P2,
// 8 and 16 bit), their base64 text, and the map_server YAML fields beside
// them, so that each case is a map_server PGM + YAML pair made in the test.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/request.hpp"
#include "tests/support/request_errors.hpp"

namespace gridsweep::maps_testing {

/// Pixels row-major, row 0 the top, as a PGM stores them.
struct Image {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<int> pixels;
};

inline std::string pgm_header(const Image& image, char kind) {
  // A comment in the header, as GIMP and map_saver write one.
  return std::string("P") + kind + "\n# CREATOR: gridsweep tests\n" + std::to_string(image.width) + " " +
         std::to_string(image.height) + "\n" + std::to_string(image.maxval) + "\n";
}

/// Binary PGM; 16-bit samples big-endian, as the format says.
inline std::string write_p5(const Image& image) {
  std::string out = pgm_header(image, '5');
  for (int value : image.pixels) {
    if (image.maxval > 255) out.push_back(static_cast<char>((value >> 8) & 0xFF));
    out.push_back(static_cast<char>(value & 0xFF));
  }
  return out;
}

/// ASCII PGM, a short line per image row.
inline std::string write_p2(const Image& image) {
  std::string out = pgm_header(image, '2');
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      out += std::to_string(image.pixels[static_cast<std::size_t>(y * image.width + x)]);
      out += x + 1 == image.width ? "\n" : " ";
    }
  }
  return out;
}

/// RFC 4648 base64 with padding, written here so that the decoder is
/// checked against an encoder that is not its own inverse.
inline std::string base64(std::string_view bytes) {
  static constexpr std::string_view kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      group = (group << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(group >> (18 - 6 * k)) & 0x3F] : '=';
    }
  }
  return out;
}

/// The map_server YAML fields of an image, as a map.yaml holds them.
struct MapYaml {
  double resolution = 0.5;
  double origin[3] = {0.0, 0.0, 0.0};
  int negate = 0;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
  std::string mode = "trinary";

  std::string text(std::string_view image_file) const {
    return "image: " + std::string(image_file) + "\nmode: " + mode +
           "\nresolution: " + std::to_string(resolution) + "\norigin: [" + std::to_string(origin[0]) + ", " +
           std::to_string(origin[1]) + ", " + std::to_string(origin[2]) +
           "]\nnegate: " + std::to_string(negate) + "\noccupied_thresh: " + std::to_string(occupied_thresh) +
           "\nfree_thresh: " + std::to_string(free_thresh) + "\n";
  }

  /// The same fields as the request's map.image carries them.
  nlohmann::json image_json(std::string_view pgm) const {
    return {{"pgm_base64", base64(pgm)},
            {"resolution", resolution},
            {"origin", {origin[0], origin[1], origin[2]}},
            {"negate", negate},
            {"occupied_thresh", occupied_thresh},
            {"free_thresh", free_thresh},
            {"mode", mode}};
  }
};

inline nlohmann::json position_robot(std::string id, double x, double y) {
  return {{"id", std::move(id)}, {"position", {{"x", x}, {"y", y}}}};
}

/// A request whose map is `map` and whose unreachable cells are ignored, so
/// that a map with islands is accepted.
inline nlohmann::json world_request(nlohmann::json map, nlohmann::json robots) {
  return {{"map", std::move(map)}, {"robots", std::move(robots)}, {"options", {{"unreachable", "ignore"}}}};
}
/// A braced list of robots is always an array: clang reads {robot} as the
/// robot itself, GCC as an array of one.
inline nlohmann::json world_request(nlohmann::json map, std::initializer_list<nlohmann::json> robots) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& robot : robots) list.push_back(robot);
  return world_request(std::move(map), std::move(list));
}

inline std::variant<api::PlanRequest, api::ProblemDetails> parse(const nlohmann::json& request,
                                                                 const api::RequestLimits& limits = {}) {
  return api::parse_plan_request(request, limits);
}

using testing_support::only_field_error;

}  // namespace gridsweep::maps_testing
