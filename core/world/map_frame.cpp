#include "core/world/map_frame.hpp"

#include <cmath>
#include <numbers>

namespace gridsweep {

namespace {

// Coordinates relative to the lower-left corner, in the map's own axes.
Point2D to_map(const MapFrame& frame, Point2D local) {
  const double c = std::cos(frame.origin.yaw);
  const double s = std::sin(frame.origin.yaw);
  return {frame.origin.x + c * local.x - s * local.y, frame.origin.y + s * local.x + c * local.y};
}

Point2D to_local(const MapFrame& frame, Point2D point) {
  const double c = std::cos(frame.origin.yaw);
  const double s = std::sin(frame.origin.yaw);
  const double dx = point.x - frame.origin.x;
  const double dy = point.y - frame.origin.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace

Point2D cell_centre(const MapFrame& frame, Cell cell) {
  const double x = (cell.col + 0.5) * frame.cell_m;
  const double y = (frame.rows - cell.row - 0.5) * frame.cell_m;
  return to_map(frame, {x, y});
}

std::optional<Cell> cell_at(const MapFrame& frame, Point2D point) {
  const Point2D local = to_local(frame, point);
  const double col = std::floor(local.x / frame.cell_m);
  const double row_from_bottom = std::floor(local.y / frame.cell_m);
  if (!std::isfinite(col) || !std::isfinite(row_from_bottom)) return std::nullopt;
  if (col < 0 || col >= frame.cols || row_from_bottom < 0 || row_from_bottom >= frame.rows)
    return std::nullopt;
  return Cell{frame.rows - 1 - static_cast<int>(row_from_bottom), static_cast<int>(col)};
}

double heading(const MapFrame& frame, Cell from, Cell to) {
  // Rows grow downwards, y grows upwards.
  const double local =
      std::atan2(static_cast<double>(from.row - to.row), static_cast<double>(to.col - from.col));
  return std::remainder(local + frame.origin.yaw, 2.0 * std::numbers::pi);
}

}  // namespace gridsweep
