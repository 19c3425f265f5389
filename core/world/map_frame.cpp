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

UnboundedCell unbounded_cell(const MapFrame& frame, Point2D point) {
  const Point2D local = to_local(frame, point);
  return {frame.rows - 1 - std::floor(local.y / frame.cell_m), std::floor(local.x / frame.cell_m)};
}

std::optional<Cell> cell_at(const MapFrame& frame, Point2D point) {
  const UnboundedCell cell = unbounded_cell(frame, point);
  if (!std::isfinite(cell.row) || !std::isfinite(cell.col)) return std::nullopt;
  if (cell.row < 0 || cell.row >= frame.rows || cell.col < 0 || cell.col >= frame.cols) return std::nullopt;
  return Cell{static_cast<int>(cell.row), static_cast<int>(cell.col)};
}

double heading(const MapFrame& frame, Cell from, Cell to) {
  // Rows grow downwards, y grows upwards.
  const double local =
      std::atan2(static_cast<double>(from.row - to.row), static_cast<double>(to.col - from.col));
  return std::remainder(local + frame.origin.yaw, 2.0 * std::numbers::pi);
}

}  // namespace gridsweep
