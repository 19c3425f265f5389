#include "core/world/waypoints.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gridsweep {

namespace {

Cell step_between(Cell from, Cell to) {
  auto sign = [](int value) { return (value > 0) - (value < 0); };
  return {sign(to.row - from.row), sign(to.col - from.col)};
}

}  // namespace

std::vector<Cell> turning_points(const std::vector<Cell>& path) {
  std::vector<Cell> points;
  if (path.empty()) return points;
  points.push_back(path.front());
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    if (step_between(path[i - 1], path[i]) != step_between(path[i], path[i + 1])) points.push_back(path[i]);
  }
  if (path.size() > 1) points.push_back(path.back());
  return points;
}

std::vector<Cell> cells_through(const std::vector<Cell>& points) {
  std::vector<Cell> cells;
  if (points.empty()) return cells;
  cells.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Cell from = points[i - 1];
    const Cell to = points[i];
    if (from.row != to.row && from.col != to.col) {
      throw std::invalid_argument("turning points " + to_string(from) + " and " + to_string(to) +
                                  " share neither a row nor a column");
    }
    const Cell step = step_between(from, to);
    for (Cell at = from; at != to;) {
      at = {at.row + step.row, at.col + step.col};
      cells.push_back(at);
    }
  }
  return cells;
}

std::vector<double> leaving_headings(const MapFrame& frame, const std::vector<Cell>& points) {
  std::vector<double> headings;
  headings.reserve(points.size());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Cell step = step_between(points[i], points[i + 1]);
    headings.push_back(heading(frame, points[i], {points[i].row + step.row, points[i].col + step.col}));
  }
  if (points.size() == 1) headings.push_back(std::remainder(frame.origin.yaw, 2.0 * std::numbers::pi));
  if (points.size() > 1) headings.push_back(headings.back());
  return headings;
}

}  // namespace gridsweep
