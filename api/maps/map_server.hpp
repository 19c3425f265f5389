#pragma once

#include "api/maps/pgm.hpp"
#include "core/world/occupancy.hpp"

namespace gridsweep::api {

/// map_server's `mode` field.
enum class ImageMode { kTrinary, kScale, kRaw };

/// The map_server YAML fields that decide what a pixel means.
struct ImageThresholds {
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
  ImageMode mode = ImageMode::kTrinary;
};

/// An OccupancyGrid value (-1 unknown, 0..100) read as map_server readers
/// read probabilities: p = value / 100; p > occupied_thresh is occupied,
/// p < free_thresh is free, anything else (and any value outside 0..100)
/// is unknown.
PixelState occupancy_value_state(int value, double occupied_thresh, double free_thresh);

/// One image pixel as nav2's map_server loads it. shade = value / maxval;
/// occ = negate ? shade : 1 - shade. trinary and scale: occ >
/// occupied_thresh is occupied, occ < free_thresh is free, anything else
/// unknown (scale's in-between shades become graded values in map_server,
/// which are not known to be free). raw: the pixel is the OccupancyGrid
/// value round(shade * 255), without negate, read by occupancy_value_state.
PixelState image_pixel_state(int value, int maxval, const ImageThresholds& thresholds);

/// The whole image as a raster, flipped so that row 0 is the bottom.
OccupancyRaster raster_from_image(const PgmImage& image, double resolution, Pose2D origin,
                                  const ImageThresholds& thresholds);

}  // namespace gridsweep::api
