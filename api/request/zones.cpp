#include "api/request/zones.hpp"

#include <algorithm>
#include <cmath>

namespace gridsweep::api::request {

namespace {

// Bounds that keep a hostile request cheap: the cells of every zone are
// listed once, and a polygon's test runs over its vertices. A repair's
// remainder lists its swept cells as rectangles, up to one a cell, so the
// number of zones is bounded by the map's cells and the cells listed in all
// by a multiple of them.
constexpr std::size_t kMinZoneLimit = 1000;
constexpr std::size_t kZoneCellsPerMapCell = 8;
constexpr std::size_t kMaxPolygonPoints = 10'000;

std::optional<ZoneKind> read_kind(const json& zone, const std::string& path, Errors& errors) {
  const json* kind = find_field(zone, "kind");
  if (kind == nullptr) {
    errors.add(child(path, "kind"),
               "is required: \"no_go\" (impassable) or \"skip\" (passable, needs no cover)");
    return std::nullopt;
  }
  if (kind->is_string() && kind->get_ref<const std::string&>() == "no_go") return ZoneKind::kNoGo;
  if (kind->is_string() && kind->get_ref<const std::string&>() == "skip") return ZoneKind::kSkip;
  errors.add(child(path, "kind"), "must be \"no_go\" or \"skip\", got " + describe(*kind));
  return std::nullopt;
}

std::optional<Cell> read_corner(const json& value, const std::string& path, const Grid& grid,
                                Errors& errors) {
  const bool pair = value.is_array() && value.size() == 2;
  const std::optional<long long> row = pair ? as_integer(value[0]) : std::nullopt;
  const std::optional<long long> col = pair ? as_integer(value[1]) : std::nullopt;
  if (!row.has_value() || !col.has_value()) {
    errors.add(path, "must be [row, col], two integers, got " + describe(value));
    return std::nullopt;
  }
  const long long r = row.value();
  const long long c = col.value();
  if (r < 0 || c < 0 || r >= grid.rows() || c >= grid.cols()) {
    errors.add(path, "must be [row, col] inside the " + std::to_string(grid.rows()) + "x" +
                         std::to_string(grid.cols()) + " map, got " + describe(value));
    return std::nullopt;
  }
  return Cell{static_cast<int>(r), static_cast<int>(c)};
}

std::optional<std::vector<int>> rectangle_cells(const json& corners, const std::string& path,
                                                const Grid& grid, Errors& errors) {
  if (!corners.is_array() || corners.size() != 2) {
    errors.add(
        path, "must be two corners [[r0, c0], [r1, c1]] of an inclusive rectangle, got " + describe(corners));
    return std::nullopt;
  }
  const auto a = read_corner(corners[0], child(path, std::size_t{0}), grid, errors);
  const auto b = read_corner(corners[1], child(path, std::size_t{1}), grid, errors);
  if (!a || !b) return std::nullopt;
  std::vector<int> cells;
  // Corners in either order name the same rectangle.
  for (int r = std::min(a->row, b->row); r <= std::max(a->row, b->row); ++r) {
    for (int c = std::min(a->col, b->col); c <= std::max(a->col, b->col); ++c)
      cells.push_back(grid.index({r, c}));
  }
  return cells;
}

std::optional<std::vector<Point2D>> read_polygon(const json& points, const std::string& path,
                                                 Errors& errors) {
  if (!points.is_array() || points.size() < 3 || points.size() > kMaxPolygonPoints) {
    errors.add(path, "must be 3 to " + std::to_string(kMaxPolygonPoints) +
                         " points [[x, y], ...] in metres in the map frame, got " + describe(points));
    return std::nullopt;
  }
  std::vector<Point2D> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const json& p = points[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        std::abs(p[0].get<double>()) > kMaxCoordinate || std::abs(p[1].get<double>()) > kMaxCoordinate) {
      errors.add(child(path, i), "must be [x, y], two numbers of metres, got " + describe(p));
      return std::nullopt;
    }
    out.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return out;
}

// Even-odd rule: a point on no edge is inside when a ray from it crosses
// the outline an odd number of times.
bool inside(const std::vector<Point2D>& polygon, Point2D p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2D a = polygon[i];
    const Point2D b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

std::vector<int> polygon_cells(const std::vector<Point2D>& polygon, const Grid& grid, const MapFrame& frame) {
  // The map frame is a rotation and a shift of the grid: the cells of the
  // vertices' bounding box in grid terms hold every cell whose centre is inside.
  double r0 = grid.rows();
  double r1 = -1;
  double c0 = grid.cols();
  double c1 = -1;
  for (const Point2D p : polygon) {
    const UnboundedCell cell = unbounded_cell(frame, p);
    r0 = std::min(r0, cell.row);
    r1 = std::max(r1, cell.row);
    c0 = std::min(c0, cell.col);
    c1 = std::max(c1, cell.col);
  }
  std::vector<int> cells;
  const int row_from = static_cast<int>(std::max(0.0, r0));
  const int row_to = static_cast<int>(std::min<double>(grid.rows() - 1, r1));
  const int col_from = static_cast<int>(std::max(0.0, c0));
  const int col_to = static_cast<int>(std::min<double>(grid.cols() - 1, c1));
  for (int r = row_from; r <= row_to; ++r) {
    for (int c = col_from; c <= col_to; ++c) {
      if (inside(polygon, cell_centre(frame, {r, c}))) cells.push_back(grid.index({r, c}));
    }
  }
  return cells;
}

std::optional<Zone> read_zone(const json& zone, const std::string& path, const Grid& grid,
                              const std::optional<MapFrame>& frame, Errors& errors) {
  if (!zone.is_object()) {
    errors.add(path, "must be an object {\"kind\", \"cells\" or \"polygon\"}, got " + describe(zone));
    return std::nullopt;
  }
  reject_unknown_fields(zone, path, "a zone", {"kind", "cells", "polygon"}, errors);
  const auto kind = read_kind(zone, path, errors);
  const json* cells = find_field(zone, "cells");
  const json* polygon = find_field(zone, "polygon");
  std::optional<std::vector<int>> found;
  if ((cells == nullptr) == (polygon == nullptr)) {
    errors.add(
        path,
        "must give one of cells (a rectangle [[r0, c0], [r1, c1]]) or polygon ([[x, y], ...] in metres)");
  } else if (cells != nullptr) {
    found = rectangle_cells(*cells, child(path, "cells"), grid, errors);
  } else if (!frame) {
    errors.add(child(path, "polygon"),
               "needs a map in metres (occupancy or image); on a map of cells give cells");
  } else if (const auto points = read_polygon(*polygon, child(path, "polygon"), errors)) {
    found = polygon_cells(*points, grid, *frame);
    if (found->empty()) {
      errors.add(child(path, "polygon"),
                 "holds no coverage cell's centre: it lies outside the map or is too thin");
      found.reset();
    }
  }
  if (!kind || !found) return std::nullopt;
  return Zone{*kind, path, std::move(*found)};
}

}  // namespace

std::vector<Zone> parse_zones(const json& zones, const std::string& path, const Grid& grid,
                              const std::optional<MapFrame>& frame, Errors& errors) {
  const std::size_t cells = static_cast<std::size_t>(grid.size());
  const std::size_t max_zones = std::max(kMinZoneLimit, cells);
  if (!zones.is_array() || zones.size() > max_zones) {
    errors.add(path,
               "must be an array of at most " + std::to_string(max_zones) + " zones, got " + describe(zones));
    return {};
  }
  std::vector<Zone> out;
  std::size_t listed = 0;
  for (std::size_t z = 0; z < zones.size(); ++z) {
    auto zone = read_zone(zones[z], child(path, z), grid, frame, errors);
    if (!zone) continue;
    listed += zone->cells.size();
    if (listed > kZoneCellsPerMapCell * cells) {
      errors.add(path, "covers more than " + std::to_string(kZoneCellsPerMapCell) +
                           " times the map's cells in all; merge overlapping zones");
      return {};
    }
    out.push_back(std::move(*zone));
  }
  return out;
}

bool check_zones_clear(const std::vector<Zone>& zones, const Grid& grid, const std::vector<Robot>& robots,
                       const std::vector<Cell>& cells, const std::string& what, Errors& errors) {
  bool clear = true;
  for (const Zone& zone : zones) {
    if (zone.kind != ZoneKind::kNoGo) continue;
    for (std::size_t r = 0; r < robots.size() && r < cells.size(); ++r) {
      // Zone cells are listed row by row: ascending indices.
      if (!std::binary_search(zone.cells.begin(), zone.cells.end(), grid.index(cells[r]))) continue;
      errors.add(zone.path, "is a no-go zone over the " + what + " " + to_string(cells[r]) + " of robot " +
                                display_id(robots[r].id) + "; a robot cannot stand in a no-go zone");
      clear = false;
    }
  }
  return clear;
}

Problem with_zones(const Grid& grid, std::vector<Robot> robots, const std::vector<Zone>& zones,
                   const std::vector<bool>& also_skip) {
  std::vector<int> no_go;
  std::vector<bool> skip = also_skip;
  skip.resize(static_cast<std::size_t>(grid.size()), false);
  bool any_skip = !also_skip.empty();
  for (const Zone& zone : zones) {
    if (zone.kind == ZoneKind::kNoGo) {
      no_go.insert(no_go.end(), zone.cells.begin(), zone.cells.end());
    } else {
      for (const int cell : zone.cells) skip[static_cast<std::size_t>(cell)] = true;
      any_skip = true;
    }
  }
  Grid passable = no_go.empty() ? grid : grid.with_blocked(no_go);
  if (!any_skip) return Problem(std::move(passable), std::move(robots));
  return Problem(std::move(passable), std::move(robots), std::move(skip));
}

}  // namespace gridsweep::api::request
