#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "core/options.hpp"
#include "core/problem.hpp"
#include "core/world/georeference.hpp"
#include "core/world/map_frame.hpp"

namespace gridsweep::api {

/// Limits are the caller's (the server's flags), never constants here.
struct RequestLimits {
  int max_cells = 4'194'304;  ///< rows * cols of the largest map accepted
  /// width * height of the largest occupancy or image map accepted, checked
  /// before its pixels are stored; the coverage grid must fit max_cells too.
  int max_map_pixels = 67'108'864;
  int max_robots = 1024;
  int default_timeout_ms = 30'000;
  int max_timeout_ms = 300'000;
  int max_depth = 64;  ///< JSON nesting depth accepted while parsing
};

/// How a robot moves in metres; only the response's estimates use it.
struct RobotMotion {
  std::optional<double> speed_m_per_s;
  double turn_time_s = 0.0;  ///< time a turn of 90 degrees costs
};

/// A request that passed every check: a valid core problem, the options with
/// every default filled in, and the deadline the client asked for (capped).
struct PlanRequest {
  Problem problem;
  PlanOptions options;
  int timeout_ms = 30'000;
  /// Set when the map came in world units (occupancy or image); the
  /// response then adds figures in metres.
  std::optional<MapFrame> frame;
  std::string frame_id = "map";     ///< the map frame's name (ROS frame_id, VDA 5050 mapId)
  std::vector<RobotMotion> motion;  ///< one per robot, request order
  /// map.georeference: where the map frame lies on the Earth (world maps only).
  std::optional<Georeference> georeference = std::nullopt;
};

using ParseResult = std::variant<PlanRequest, ProblemDetails>;

/// Parses JSON text under limits.max_depth; malformed text gives
/// kMalformedJson naming where it goes wrong.
std::variant<nlohmann::json, ProblemDetails> parse_json_body(std::string_view body,
                                                             const RequestLimits& limits);

/// Parses and validates a request body. Malformed JSON or nesting deeper
/// than limits.max_depth gives kMalformedJson; anything semantically wrong
/// gives kInvalidRequest with one FieldError per fault found.
ParseResult parse_plan_request(std::string_view body, const RequestLimits& limits);
ParseResult parse_plan_request(const nlohmann::json& body, const RequestLimits& limits);
/// A std::string or a literal is text to parse, not a JSON string value;
/// these overloads keep such calls from being ambiguous.
inline ParseResult parse_plan_request(const std::string& body, const RequestLimits& limits) {
  return parse_plan_request(std::string_view(body), limits);
}
inline ParseResult parse_plan_request(const char* body, const RequestLimits& limits) {
  return parse_plan_request(std::string_view(body), limits);
}

}  // namespace gridsweep::api
