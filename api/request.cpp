#include "api/request.hpp"

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "api/request/fields.hpp"
#include "api/request/map.hpp"
#include "api/request/options.hpp"
#include "api/request/robots.hpp"
#include "api/request/zones.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;
using request::describe;
using request::Errors;
using request::join;
using request::parse_map;
using request::parse_options;
using request::parse_robots;
using request::ParsedMap;
using request::ParsedOptions;
using request::ParsedRobots;
using request::reject_unknown_fields;
using request::Zone;

constexpr std::size_t kUnreachableExamples = 5;

void check_reachability(const Problem& problem, bool world, Errors& errors) {
  const std::vector<int> unreachable = problem.unreachable_cells();
  if (unreachable.empty()) return;
  std::vector<std::string> examples;
  for (std::size_t i = 0; i < std::min(unreachable.size(), kUnreachableExamples); ++i) {
    examples.push_back(to_string(problem.grid().cell(unreachable[i])));
  }
  const bool one = unreachable.size() == 1;
  // A map in metres cannot be edited cell by cell in the request.
  const std::string remedy =
      world ? (one ? "; give it a robot" : "; give them a robot")
            : (one ? "; give it a robot, block it with '#'" : "; give them a robot, block them with '#'");
  errors.add("/map", std::to_string(unreachable.size()) + (one ? " free cell cannot" : " free cells cannot") +
                         " be reached from any robot start" + (one ? ": " : ", e.g. ") + join(examples) +
                         remedy + ", or set options.unreachable to \"ignore\"");
}

/// The zones of /map; none when a no-go zone covers a start, the one fault
/// that leaves no problem to build.
std::optional<std::vector<Zone>> map_zones(const json& body, const Grid& grid,
                                           const std::optional<MapFrame>& frame,
                                           const std::vector<Robot>& robots, Errors& errors) {
  const json& map = body.at("map");
  const auto it = map.find("zones");
  if (it == map.end()) return std::vector<Zone>{};
  std::vector<Zone> zones = request::parse_zones(*it, "/map/zones", grid, frame, errors);
  std::vector<Cell> starts;
  starts.reserve(robots.size());
  for (const Robot& robot : robots) starts.push_back(robot.start);
  if (!request::check_zones_clear(zones, grid, robots, starts, "start", errors)) return std::nullopt;
  return zones;
}

ProblemDetails invalid_request(Errors& errors) { return request::invalid(errors, "request"); }

}  // namespace

ParseResult parse_plan_request(const json& body, const RequestLimits& limits) {
  Errors errors;
  if (!body.is_object()) {
    errors.add("", "must be a JSON object with map, robots and options, got " + describe(body));
    return invalid_request(errors);
  }
  reject_unknown_fields(body, "", "a plan request", {"map", "robots", "options"}, errors);

  ParsedMap map;
  if (const auto it = body.find("map"); it != body.end()) {
    map = parse_map(*it, limits, errors);
  } else {
    errors.add("/map", "is required: the grid to cover, as rows, cols and cells");
  }
  ParsedRobots robots;
  if (const auto it = body.find("robots"); it != body.end()) {
    robots = parse_robots(*it, map, limits, errors);
  } else {
    errors.add("/robots", "is required: the robots, each with an id and a start [row, col]");
  }
  const auto options_it = body.find("options");
  const ParsedOptions options =
      parse_options(options_it == body.end() ? nullptr : &*options_it, limits, errors);

  if (!map.grid || robots.robots.empty()) return invalid_request(errors);
  const auto zones = map_zones(body, *map.grid, map.frame, robots.robots, errors);
  if (!zones) return invalid_request(errors);
  Problem problem = request::with_zones(*map.grid, std::move(robots.robots), *zones);
  if (options.unreachable_valid && options.plan.unreachable == UnreachablePolicy::kReject) {
    check_reachability(problem, map.world, errors);
  }
  if (!errors.empty()) return invalid_request(errors);
  return PlanRequest{
      std::move(problem),       options.plan,    options.timeout_ms, map.frame, std::move(map.frame_id),
      std::move(robots.motion), map.georeference};
}

namespace {

struct TooDeep {};

// The byte offset nlohmann reports is one-based and may point one past the
// end; people read lines and columns.
std::string position_text(std::string_view body, std::size_t byte) {
  const std::size_t offset = std::min(byte == 0 ? 0 : byte - 1, body.size());
  const auto line = 1 + std::count(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  const auto last_newline = body.rfind('\n', offset == 0 ? std::string_view::npos : offset - 1);
  const auto column =
      offset - (last_newline == std::string_view::npos || offset == 0 ? 0 : last_newline + 1) + 1;
  return "byte " + std::to_string(byte) + " (line " + std::to_string(line) + ", column " +
         std::to_string(column) + ")";
}

// nlohmann's own wording for what it expected, without the "last read"
// token, which can be a long stretch of the client's document.
std::string syntax_reason(const json::parse_error& error) {
  std::string_view what = error.what();
  const auto start = what.find(": syntax error");
  if (start == std::string_view::npos) return "syntax error";
  what.remove_prefix(start + 2);
  what = what.substr(0, what.find("; last read"));
  return std::string(what.substr(0, 160));
}

ProblemDetails malformed(std::string message) {
  std::string detail = "The request body is not valid JSON: " + message + ".";
  return make_problem(ErrorCode::kMalformedJson, std::move(detail), {{"", std::move(message)}});
}

}  // namespace

std::variant<nlohmann::json, ProblemDetails> parse_json_body(std::string_view body,
                                                             const RequestLimits& limits) {
  // nlohmann builds the document as it parses; the callback refuses a
  // container that would nest deeper than the limit before it is opened,
  // so hostile nesting costs nothing.
  const int max_depth = limits.max_depth;
  const auto refuse_deep = [max_depth](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= max_depth) {
      throw TooDeep{};
    }
    return true;
  };
  try {
    return json::parse(body.begin(), body.end(), refuse_deep);
  } catch (const TooDeep&) {
    return malformed("it nests deeper than the limit of " + std::to_string(max_depth) + " levels");
  } catch (const json::parse_error& error) {
    if (body.find_first_not_of(" \t\r\n") == std::string_view::npos) return malformed("the body is empty");
    return malformed(syntax_reason(error) + " at " + position_text(body, error.byte));
  } catch (const json::exception&) {
    return malformed("it holds a number too large to represent");
  }
}

ParseResult parse_plan_request(std::string_view body, const RequestLimits& limits) {
  auto document = parse_json_body(body, limits);
  if (auto* problem = std::get_if<ProblemDetails>(&document)) return std::move(*problem);
  return parse_plan_request(std::get<json>(document), limits);
}

}  // namespace gridsweep::api
