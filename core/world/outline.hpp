#pragma once

#include <vector>

#include "core/world/map_frame.hpp"

namespace gridsweep {

/// A closed ring of the map frame: the first corner is repeated at the end,
/// as GeoJSON writes rings.
using Ring = std::vector<Point2D>;

/// A polygon of the map frame: one outer ring, counter-clockwise, and its
/// holes, clockwise (the right-hand rule of RFC 7946).
struct Polygon2D {
  Ring outer;
  std::vector<Ring> holes;
};

/// The outlines of the regions of a grid: owner[row * cols + col] names the
/// region a cell belongs to (0..regions-1) or is negative for none. Each
/// region comes back as polygons whose union is exactly its cells, with a
/// corner only where the outline turns. No ring crosses or touches itself
/// (each is an OGC simple ring): regions that touch themselves only at a
/// corner are split there into polygons that share that corner, and a hole
/// that meets its outer ring or another hole at a corner is a ring of its
/// own that shares that corner. Throws std::invalid_argument unless owner
/// holds frame.rows * frame.cols entries.
std::vector<std::vector<Polygon2D>> region_outlines(const MapFrame& frame, const std::vector<int>& owner,
                                                    int regions);

}  // namespace gridsweep
