#pragma once

#include <optional>
#include <string>
#include <vector>

#include "api/request/fields.hpp"
#include "api/request/map.hpp"
#include "core/grid.hpp"
#include "core/problem.hpp"
#include "core/world/map_frame.hpp"

namespace gridsweep::api::request {

enum class ZoneKind { kNoGo, kSkip };

/// A zone as the request gives it, resolved to coverage cells.
struct Zone {
  ZoneKind kind = ZoneKind::kSkip;
  std::string path;        ///< its JSON Pointer, for errors that name it
  std::vector<int> cells;  ///< cell indices of the grid, ascending
};

/// Reads a list of zones at `path` (/map/zones, or /zones of a repair):
/// inclusive cell rectangles on any map, polygons in metres on maps in
/// metres (`frame` set), where a coverage cell is in the zone when its
/// centre lies inside. Invalid zones are reported and left out.
std::vector<Zone> parse_zones(const json& zones, const std::string& path, const Grid& grid,
                              const std::optional<MapFrame>& frame, Errors& errors);

/// Reports each no-go zone that covers one of `cells` (a robot's start or
/// current cell), naming the zone and the robot; `what` says which cell it
/// is ("start", "current cell"). True when none does.
bool check_zones_clear(const std::vector<Zone>& zones, const Grid& grid, const std::vector<Robot>& robots,
                       const std::vector<Cell>& cells, const std::string& what, Errors& errors);

/// The problem with the zones applied: no-go cells become obstacles, skip
/// cells (and `also_skip`, when given) need no cover. The robots must stand
/// clear of every no-go zone (check_zones_clear).
Problem with_zones(const Grid& grid, std::vector<Robot> robots, const std::vector<Zone>& zones,
                   const std::vector<bool>& also_skip = {});

}  // namespace gridsweep::api::request
