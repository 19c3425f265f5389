#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/world/map_frame.hpp"

namespace gridsweep {

/// What a robot map says about one of its pixels.
enum class PixelState : std::uint8_t { kFree, kOccupied, kUnknown };

/// A robot map as fleets hold it (nav_msgs/OccupancyGrid): `pixels` is
/// row-major with row 0 at the BOTTOM, `origin` is the pose of the
/// lower-left corner of pixel (0, 0), `resolution` is metres per pixel.
struct OccupancyRaster {
  int width = 0;
  int height = 0;
  double resolution = 1.0;
  Pose2D origin;
  std::vector<PixelState> pixels;

  PixelState at(int x, int y_from_bottom) const {
    return pixels[static_cast<std::size_t>(y_from_bottom) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

/// Rows and cols of a coverage grid before it is built, wide enough for
/// any request, so that limits are checked before anything is allocated.
struct CoverageSize {
  double rows = 0;
  double cols = 0;
};

/// The coverage grid's size over a raster: every cell that overlaps the map,
/// the partial cells along the top and right edges included.
CoverageSize coverage_size(const OccupancyRaster& raster, double cell_m);

/// Why a coverage cell is free or blocked, in the order the checks run.
enum class CellVerdict : std::uint8_t {
  kFree,
  kPastEdge,  ///< the cell reaches past the map's edge
  kOccupied,  ///< a pixel under it is occupied
  kUnknown,   ///< a pixel under it is unknown, and unknown counts as an obstacle
};

/// The coverage grid and where it lies in the map frame (its origin is the
/// raster's; coverage row 0 is the top, as for `cells`).
struct CoverageMap {
  Grid grid;
  MapFrame frame;
};

/// Resamples a raster to square coverage cells of side `cell_m`. A cell is
/// free only when every pixel under it is free (or unknown, when
/// `unknown_is_free`); a pixel is under a cell when their areas overlap by
/// more than a tiny fraction of a pixel, so cell_m need not be a multiple of
/// the resolution. Throws std::invalid_argument unless the raster holds
/// width * height pixels, resolution and cell_m are positive and finite,
/// and the grid fits an int.
CoverageMap resample(const OccupancyRaster& raster, double cell_m, bool unknown_is_free);

/// The verdict on one cell of the frame that resample() returns.
CellVerdict cell_verdict(const OccupancyRaster& raster, const MapFrame& frame, Cell cell,
                         bool unknown_is_free);

}  // namespace gridsweep
