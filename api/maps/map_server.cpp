#include "api/maps/map_server.hpp"

#include <cmath>
#include <vector>

namespace gridsweep::api {

PixelState occupancy_value_state(int value, double occupied_thresh, double free_thresh) {
  if (value < 0 || value > 100) return PixelState::kUnknown;
  const double p = value / 100.0;
  if (p > occupied_thresh) return PixelState::kOccupied;
  if (p < free_thresh) return PixelState::kFree;
  return PixelState::kUnknown;
}

PixelState image_pixel_state(int value, int maxval, const ImageThresholds& thresholds) {
  const double shade = static_cast<double>(value) / maxval;
  switch (thresholds.mode) {
    case ImageMode::kTrinary:
    case ImageMode::kScale: {
      const double occ = thresholds.negate ? shade : 1.0 - shade;
      if (occ > thresholds.occupied_thresh) return PixelState::kOccupied;
      if (occ < thresholds.free_thresh) return PixelState::kFree;
      return PixelState::kUnknown;
    }
    case ImageMode::kRaw:
      return occupancy_value_state(static_cast<int>(std::lround(shade * 255.0)), thresholds.occupied_thresh,
                                   thresholds.free_thresh);
  }
  return PixelState::kUnknown;
}

OccupancyRaster raster_from_image(const PgmImage& image, double resolution, Pose2D origin,
                                  const ImageThresholds& thresholds) {
  OccupancyRaster raster{image.width, image.height, resolution, origin, {}};
  raster.pixels.resize(image.pixels.size());
  // At most 65536 values against millions of pixels: each is judged once.
  std::vector<PixelState> state_of(static_cast<std::size_t>(image.maxval) + 1);
  for (int value = 0; value <= image.maxval; ++value) {
    state_of[static_cast<std::size_t>(value)] = image_pixel_state(value, image.maxval, thresholds);
  }
  const auto width = static_cast<std::size_t>(image.width);
  for (std::size_t top_row = 0; top_row < static_cast<std::size_t>(image.height); ++top_row) {
    const std::size_t bottom_row = static_cast<std::size_t>(image.height) - 1 - top_row;
    for (std::size_t x = 0; x < width; ++x) {
      raster.pixels[bottom_row * width + x] = state_of[image.pixels[top_row * width + x]];
    }
  }
  return raster;
}

}  // namespace gridsweep::api
