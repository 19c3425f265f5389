#include "api/export/plan_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <nlohmann/json.hpp>

#include "api/json_text.hpp"
#include "core/world/waypoints.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

// The first fault found; reading stops there, the document is ours.
struct Fault {
  std::string path;
  std::string message;
};

using Read = std::optional<Fault>;

bool is_int(const json& value) { return value.is_number_integer() || value.is_number_unsigned(); }

bool is_finite_number(const json& value) { return value.is_number() && std::isfinite(value.get<double>()); }

Read read_assignment(const json& document, ExportPlan& plan, int robots) {
  const auto it = document.find("assignment");
  if (it == document.end() || !it->is_array() || it->empty()) {
    return Fault{"/assignment", "must be a non-empty array of rows"};
  }
  const std::size_t cols = it->front().is_array() ? it->front().size() : 0;
  if (cols == 0) return Fault{"/assignment/0", "must be a non-empty array"};
  for (std::size_t r = 0; r < it->size(); ++r) {
    const json& row = (*it)[r];
    const std::string where = "/assignment/" + std::to_string(r);
    if (!row.is_array() || row.size() != cols)
      return Fault{where, "must hold " + std::to_string(cols) + " cells"};
    for (std::size_t c = 0; c < cols; ++c) {
      const json& owner = row[c];
      if (!is_int(owner) || owner.get<long long>() < -1 || owner.get<long long>() >= robots) {
        return Fault{where + "/" + std::to_string(c),
                     "must be -1 or a robot index below " + std::to_string(robots)};
      }
      plan.owner.push_back(owner.get<int>());
    }
  }
  plan.frame.rows = static_cast<int>(it->size());
  plan.frame.cols = static_cast<int>(cols);
  return std::nullopt;
}

// map_frame.georeference as the response writes it: degrees, in the ranges
// the request parser allows.
Read read_georeference(const json& frame, ExportPlan& plan) {
  const auto it = frame.find("georeference");
  if (it == frame.end()) return std::nullopt;
  if (!it->is_object()) return Fault{"/map_frame/georeference", "must be an object"};
  struct Angle {
    const char* name;
    int limit;
    double* into;
  };
  Georeference geo;
  for (const Angle& angle :
       {Angle{"latitude", 85, &geo.latitude_deg}, Angle{"longitude", 180, &geo.longitude_deg},
        Angle{"heading", 360, &geo.heading_deg}}) {
    const auto value = it->find(angle.name);
    if (value == it->end() || !is_finite_number(*value) || std::abs(value->get<double>()) > angle.limit) {
      std::string message = "must be a number of degrees in [-";
      message += std::to_string(angle.limit);
      message += ", ";
      message += std::to_string(angle.limit);
      message += "]";
      return Fault{std::string("/map_frame/georeference/") + angle.name, std::move(message)};
    }
    *angle.into = value->get<double>();
  }
  plan.georeference = geo;
  return std::nullopt;
}

Read read_map_frame(const json& document, ExportPlan& plan) {
  const auto it = document.find("map_frame");
  if (it == document.end()) {
    plan.unit_frame = true;
    return std::nullopt;
  }
  const json& frame = *it;
  if (!frame.is_object()) return Fault{"/map_frame", "must be an object"};
  const auto id = frame.find("frame_id");
  if (id == frame.end() || !id->is_string() || id->get<std::string>().empty())
    return Fault{"/map_frame/frame_id", "must be a non-empty string"};
  const auto cell = frame.find("coverage_cell_m");
  if (cell == frame.end() || !is_finite_number(*cell) || cell->get<double>() <= 0.0)
    return Fault{"/map_frame/coverage_cell_m", "must be a number > 0"};
  const auto origin = frame.find("origin");
  if (origin == frame.end() || !origin->is_array() || origin->size() != 3 ||
      !std::all_of(origin->begin(), origin->end(), is_finite_number))
    return Fault{"/map_frame/origin", "must be [x, y, yaw], three numbers"};
  for (const char* key : {"rows", "cols"}) {
    const int expected = std::string_view(key) == "rows" ? plan.frame.rows : plan.frame.cols;
    const auto size = frame.find(key);
    if (size == frame.end() || !is_int(*size) || size->get<long long>() != expected)
      return Fault{std::string("/map_frame/") + key,
                   "must be " + std::to_string(expected) + ", as the assignment"};
  }
  plan.frame_id = id->get<std::string>();
  plan.frame.cell_m = cell->get<double>();
  plan.frame.origin = {(*origin)[0].get<double>(), (*origin)[1].get<double>(), (*origin)[2].get<double>()};
  return read_georeference(frame, plan);
}

Read read_path(const json& value, const std::string& where, const MapFrame& frame, std::vector<Cell>& path) {
  if (!value.is_array() || value.empty()) return Fault{where, "must be a non-empty array of [row, col]"};
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& cell = value[i];
    const std::string at = where + "/" + std::to_string(i);
    if (!cell.is_array() || cell.size() != 2 || !is_int(cell[0]) || !is_int(cell[1]))
      return Fault{at, "must be [row, col]"};
    const long long row = cell[0].get<long long>();
    const long long col = cell[1].get<long long>();
    if (row < 0 || row >= frame.rows || col < 0 || col >= frame.cols)
      return Fault{at, "must lie inside the " + std::to_string(frame.rows) + "x" +
                           std::to_string(frame.cols) + " map"};
    const Cell next{static_cast<int>(row), static_cast<int>(col)};
    if (!path.empty() && std::abs(next.row - path.back().row) + std::abs(next.col - path.back().col) != 1)
      return Fault{at, "must be a 4-neighbour of the cell before it"};
    path.push_back(next);
  }
  return std::nullopt;
}

std::vector<Waypoint> waypoints_of(const MapFrame& frame, const std::vector<Cell>& path) {
  const std::vector<Cell> points = turning_points(path);
  const std::vector<double> headings = leaving_headings(frame, points);
  std::vector<Waypoint> waypoints;
  waypoints.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    waypoints.push_back({points[i], cell_centre(frame, points[i]), headings[i]});
  }
  return waypoints;
}

Read read_robots(const json& robots, ExportPlan& plan) {
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const json& robot = robots[r];
    const std::string where = "/robots/" + std::to_string(r);
    if (!robot.is_object()) return Fault{where, "must be an object"};
    const auto id = robot.find("id");
    if (id == robot.end() || !id->is_string()) return Fault{where + "/id", "must be a string"};
    const auto path = robot.find("path");
    if (path == robot.end()) return Fault{where + "/path", "is missing"};
    ExportRobot entry{id->get<std::string>(), {}, {}};
    if (auto fault = read_path(*path, where + "/path", plan.frame, entry.path)) return fault;
    entry.waypoints = waypoints_of(plan.frame, entry.path);
    plan.robots.push_back(std::move(entry));
  }
  return std::nullopt;
}

Read read_document(const json& document, ExportPlan& plan) {
  if (!document.is_object()) return Fault{"", "must be a plan response object"};
  const auto robots = document.find("robots");
  if (robots == document.end() || !robots->is_array() || robots->empty())
    return Fault{"/robots", "must be a non-empty array"};
  if (const auto id = document.find("id"); id != document.end()) {
    if (!id->is_string()) return Fault{"/id", "must be a string"};
    plan.plan_id = id->get<std::string>();
  }
  if (auto fault = read_assignment(document, plan, static_cast<int>(robots->size()))) return fault;
  if (auto fault = read_map_frame(document, plan)) return fault;
  return read_robots(*robots, plan);
}

}  // namespace

std::variant<ExportPlan, ProblemDetails> read_plan_document(const nlohmann::json& response) {
  ExportPlan plan;
  if (auto fault = read_document(response, plan)) {
    return make_problem(ErrorCode::kInvalidRequest,
                        "the document is not a plan response that can be exported",
                        {{fault->path, fault->message}});
  }
  return plan;
}

std::string json_body(const nlohmann::json& document, bool pretty) {
  return pretty ? to_pretty_text(document) : to_compact_text(document);
}

}  // namespace gridsweep::api
