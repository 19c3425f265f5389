// GeoJSON (RFC 7946): WGS 84 longitude and latitude when the plan has a
// georeference, else metres of the map frame; the `coordinates_in` and
// map_frame members say which.
#include <nlohmann/json.hpp>

#include "api/export/formats.hpp"
#include "api/rounding.hpp"
#include "core/world/georeference.hpp"
#include "core/world/outline.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

// Degrees to 1e-9 (0.1 mm on the ground): far below a cell, so outlines
// keep their shape.
double round_degrees(double value) { return rounded(value, 1e9); }

// A map-frame point as an RFC 7946 position: [lon, lat] with a
// georeference, [x, y] metres without.
json position_json(const ExportPlan& plan, Point2D point) {
  if (plan.georeference) {
    const LonLat at = to_wgs84(*plan.georeference, point);
    return json::array({round_degrees(at.lon), round_degrees(at.lat)});
  }
  return json::array({round_metres(point.x), round_metres(point.y)});
}

json ring_json(const ExportPlan& plan, const Ring& ring) {
  json positions = json::array();
  for (const Point2D& point : ring) positions.push_back(position_json(plan, point));
  return positions;
}

json multipolygon_json(const ExportPlan& plan, const std::vector<Polygon2D>& polygons) {
  json coordinates = json::array();
  for (const Polygon2D& polygon : polygons) {
    json rings = json::array({ring_json(plan, polygon.outer)});
    for (const Ring& hole : polygon.holes) rings.push_back(ring_json(plan, hole));
    coordinates.push_back(std::move(rings));
  }
  return {{"type", "MultiPolygon"}, {"coordinates", std::move(coordinates)}};
}

// A LineString needs two positions; a robot that stays on its start cell
// gives that position twice.
json linestring_json(const ExportPlan& plan, const ExportRobot& robot) {
  json coordinates = json::array();
  for (const Waypoint& point : robot.waypoints) coordinates.push_back(position_json(plan, point.at));
  if (coordinates.size() == 1) coordinates.push_back(coordinates.front());
  return {{"type", "LineString"}, {"coordinates", std::move(coordinates)}};
}

json feature_json(json geometry, json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

json map_frame_json(const ExportPlan& plan) {
  const MapFrame& frame = plan.frame;
  json out = {{"frame_id", plan.frame_id},
              {"coverage_cell_m", frame.cell_m},
              {"origin", json::array({frame.origin.x, frame.origin.y, frame.origin.yaw})},
              {"rows", frame.rows},
              {"cols", frame.cols},
              {"units", "m"}};
  if (const auto& geo = plan.georeference) {
    out["georeference"] = {
        {"latitude", geo->latitude_deg}, {"longitude", geo->longitude_deg}, {"heading", geo->heading_deg}};
  }
  return out;
}

}  // namespace

Export render_geojson(const ExportPlan& plan, bool pretty) {
  const int robots = static_cast<int>(plan.robots.size());
  const auto outlines = region_outlines(plan.frame, plan.owner, robots);
  std::vector<int> area_cells(plan.robots.size(), 0);
  for (int owner : plan.owner) {
    if (owner >= 0) ++area_cells[static_cast<std::size_t>(owner)];
  }
  // Sub-areas first, so that a viewer draws the paths on top of them.
  json features = json::array();
  for (std::size_t r = 0; r < plan.robots.size(); ++r) {
    const double cell_area = plan.frame.cell_m * plan.frame.cell_m;
    features.push_back(feature_json(multipolygon_json(plan, outlines[r]),
                                    {{"kind", "sub_area"},
                                     {"robot_id", plan.robots[r].id},
                                     {"robot_index", r},
                                     {"area_cells", area_cells[r]},
                                     {"area_m2", round_metres(area_cells[r] * cell_area)}}));
  }
  for (std::size_t r = 0; r < plan.robots.size(); ++r) {
    const ExportRobot& robot = plan.robots[r];
    const double length_m = static_cast<double>(robot.path.size() - 1) * plan.frame.cell_m;
    features.push_back(
        feature_json(linestring_json(plan, robot), {{"kind", "path"},
                                                    {"robot_id", robot.id},
                                                    {"robot_index", r},
                                                    {"path_length_m", round_metres(length_m)}}));
  }
  // Not "crs" (RFC 7946 removed it) but a member of our own, so that a
  // reader never takes map metres for degrees.
  const json collection = {{"type", "FeatureCollection"},
                           {"coordinates_in", plan.georeference ? "wgs84_lon_lat_deg" : "map_frame_m"},
                           {"map_frame", map_frame_json(plan)},
                           {"features", std::move(features)}};
  return {json_body(collection, pretty), "application/geo+json", "geojson"};
}

}  // namespace gridsweep::api
