#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/world/outline.hpp"

namespace gridsweep::api::testing {

/// Shoelace area of a closed ring: positive when counter-clockwise.
inline double signed_area(const Ring& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    twice += ring[i].x * ring[i + 1].y - ring[i + 1].x * ring[i].y;
  }
  return twice / 2.0;
}

inline double polygons_area(const std::vector<Polygon2D>& polygons) {
  double area = 0.0;
  for (const Polygon2D& polygon : polygons) {
    area += signed_area(polygon.outer);
    for (const Ring& hole : polygon.holes) area += signed_area(hole);
  }
  return area;
}

inline bool ring_contains(const Ring& ring, Point2D p) {
  bool inside = false;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const Point2D a = ring[i];
    const Point2D b = ring[i + 1];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

/// How many of the polygons hold the point (inside the outer ring, outside
/// every hole); 1 for a covered point, 0 for an uncovered one.
inline int covering_count(const std::vector<Polygon2D>& polygons, Point2D p) {
  int count = 0;
  for (const Polygon2D& polygon : polygons) {
    if (!ring_contains(polygon.outer, p)) continue;
    bool in_hole = false;
    for (const Ring& hole : polygon.holes) in_hole = in_hole || ring_contains(hole, p);
    if (!in_hole) ++count;
  }
  return count;
}

/// A GeoJSON MultiPolygon's coordinates back as polygons.
inline std::vector<Polygon2D> polygons_of(const nlohmann::json& coordinates) {
  std::vector<Polygon2D> polygons;
  for (const auto& rings : coordinates) {
    Polygon2D polygon;
    for (std::size_t i = 0; i < rings.size(); ++i) {
      Ring ring;
      for (const auto& position : rings[i])
        ring.push_back({position[0].get<double>(), position[1].get<double>()});
      if (i == 0) {
        polygon.outer = std::move(ring);
      } else {
        polygon.holes.push_back(std::move(ring));
      }
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

/// Rings closed, outer rings counter-clockwise and holes clockwise, at
/// least four positions each, and a corner only where the outline turns.
inline ::testing::AssertionResult well_formed(const std::vector<Polygon2D>& polygons) {
  auto check_ring = [](const Ring& ring, bool outer) -> std::string {
    if (ring.size() < 5) return "a ring of " + std::to_string(ring.size()) + " positions";
    if (std::abs(ring.front().x - ring.back().x) > 1e-9 || std::abs(ring.front().y - ring.back().y) > 1e-9)
      return "an open ring";
    if ((signed_area(ring) > 0) != outer)
      return outer ? "a clockwise outer ring" : "a counter-clockwise hole";
    const std::size_t n = ring.size() - 1;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2D a = ring[(i + n - 1) % n];
      const Point2D b = ring[i];
      const Point2D c = ring[(i + 1) % n];
      const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
      if (std::abs(cross) < 1e-9)
        return "a corner at position " + std::to_string(i) + " where the ring goes straight";
    }
    return "";
  };
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    if (auto fault = check_ring(polygons[p].outer, true); !fault.empty())
      return ::testing::AssertionFailure() << "polygon " << p << ": " << fault;
    for (const Ring& hole : polygons[p].holes) {
      if (auto fault = check_ring(hole, false); !fault.empty())
        return ::testing::AssertionFailure() << "polygon " << p << " hole: " << fault;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace gridsweep::api::testing
