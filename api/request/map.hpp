#pragma once

#include <optional>
#include <string>

#include "api/request/fields.hpp"
#include "core/grid.hpp"
#include "core/world/georeference.hpp"
#include "core/world/map_frame.hpp"
#include "core/world/occupancy.hpp"

namespace gridsweep::api::request {

constexpr double kMaxCoordinate = 1e9;  // metres from the map frame's origin

// A map as the rest of the request sees it. `world` is set for occupancy
// and image maps even when they are invalid, so that robots are read by
// the rules of that kind of map; frame and raster are set once the
// coverage grid is built.
struct ParsedMap {
  std::optional<Grid> grid;
  bool world = false;
  std::optional<MapFrame> frame;
  std::string frame_id = "map";
  std::optional<OccupancyRaster> raster;
  bool unknown_is_free = false;
  std::optional<Georeference> georeference;  ///< map.georeference, world maps only
};

/// Reads /map, in whichever of its forms the request gives.
ParsedMap parse_map(const json& map, const RequestLimits& limits, Errors& errors);
/// A map of cells: rows, cols and a string of '.' and '#' per row.
std::optional<Grid> parse_cells_map(const json& map, const RequestLimits& limits, Errors& errors);
/// A map in metres (occupancy or image), resampled to its coverage grid.
ParsedMap parse_world_map(const json& map, const RequestLimits& limits, Errors& errors);

}  // namespace gridsweep::api::request
