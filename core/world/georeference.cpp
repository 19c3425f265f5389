#include "core/world/georeference.hpp"

#include <cmath>
#include <numbers>

namespace gridsweep {

namespace {

constexpr double kSemiMajorM = 6378137.0;            // WGS 84 a
constexpr double kFlattening = 1.0 / 298.257223563;  // WGS 84 f
constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

LonLat to_wgs84(const Georeference& reference, Point2D point) {
  // East and north of the origin: +x has the heading's bearing, +y is a
  // quarter turn counter-clockwise from it (a right-handed frame, z up).
  const double heading = radians(reference.heading_deg);
  const double east = point.x * std::sin(heading) - point.y * std::cos(heading);
  const double north = point.x * std::cos(heading) + point.y * std::sin(heading);
  // Meridian and prime-vertical radii of curvature at the origin.
  const double lat0 = radians(reference.latitude_deg);
  const double w2 = 1.0 - kEccentricity2 * std::sin(lat0) * std::sin(lat0);
  const double meridian = kSemiMajorM * (1.0 - kEccentricity2) / (w2 * std::sqrt(w2));
  const double prime_vertical = kSemiMajorM / std::sqrt(w2);
  return {reference.longitude_deg + degrees(east / (prime_vertical * std::cos(lat0))),
          reference.latitude_deg + degrees(north / meridian)};
}

}  // namespace gridsweep
