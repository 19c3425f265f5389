#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "api/error.hpp"
#include "core/grid.hpp"
#include "core/world/georeference.hpp"
#include "core/world/map_frame.hpp"

namespace gridsweep::api {

/// A turning point of a path, in the map frame.
struct Waypoint {
  Cell cell;
  Point2D at;      ///< the cell's centre, metres
  double heading;  ///< radians: the leg leaving it (the last keeps the one before)
};

struct ExportRobot {
  std::string id;
  std::vector<Cell> path;
  std::vector<Waypoint> waypoints;
};

/// What every export needs of a plan response, read back from the document
/// alone.
struct ExportPlan {
  std::string plan_id;  ///< empty when the document has no id (the CLI)
  std::string frame_id = "map";
  MapFrame frame;
  bool unit_frame = false;                   ///< the document has no map_frame (a `cells` map)
  std::optional<Georeference> georeference;  ///< map_frame.georeference, when the request gave one
  std::vector<ExportRobot> robots;
  std::vector<int> owner;  ///< assignment, row-major; -1 for no robot
};

/// Reads a plan response; kInvalidRequest with the JSON Pointer of the first
/// fault when it is not one.
std::variant<ExportPlan, ProblemDetails> read_plan_document(const nlohmann::json& response);

/// nlohmann::json text, compact or indented as the CLI's --pretty, for the
/// JSON formats.
std::string json_body(const nlohmann::json& document, bool pretty);

}  // namespace gridsweep::api
