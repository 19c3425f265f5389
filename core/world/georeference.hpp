#pragma once

#include "core/world/map_frame.hpp"

namespace gridsweep {

/// Where the map frame lies on the Earth: the WGS 84 position of the map
/// frame's origin (x = y = 0) and the compass bearing of its +x axis.
struct Georeference {
  double latitude_deg = 0.0;   ///< [-85, 85]
  double longitude_deg = 0.0;  ///< [-180, 180]
  double heading_deg = 90.0;   ///< clockwise from true north: 90 = +x points east (ENU)
};

/// A WGS 84 position, degrees, in RFC 7946 order.
struct LonLat {
  double lon = 0.0;
  double lat = 0.0;
};

/// A point of the map frame in WGS 84, by the local tangent plane at the
/// georeference's origin (the map frame is taken as flat there, with the
/// ellipsoid's radii of curvature at the origin's latitude). The error grows
/// with the square of the distance from the origin and with tan|latitude|:
/// within 1 km, 0.09 m at 45 degrees, 0.16 m at 60, 0.25 m at 70 against
/// the geodesic (docs/exports.md).
LonLat to_wgs84(const Georeference& reference, Point2D point);

}  // namespace gridsweep
