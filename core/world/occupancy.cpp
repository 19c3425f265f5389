#include "core/world/occupancy.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gridsweep {

namespace {

// Overlaps and edges closer than this (a millionth of a pixel, or of a
// cell) are rounding, not geometry: a 0.1 m cell over 0.05 m pixels covers
// exactly two of them although 0.1 / 0.05 need not be 2 in floating point.
constexpr double kEpsilon = 1e-6;

// The pixels [first, end) under one coverage cell along one axis, and
// whether the cell reaches past the last pixel.
struct PixelSpan {
  long long first = 0;
  long long end = 0;
  bool past_edge = false;
};

PixelSpan pixel_span(long long cell, double pixels_per_cell, int pixel_count) {
  const double lo = static_cast<double>(cell) * pixels_per_cell;
  const double hi = static_cast<double>(cell + 1) * pixels_per_cell;
  PixelSpan span;
  span.first = static_cast<long long>(std::floor(lo + kEpsilon));
  span.end = static_cast<long long>(std::ceil(hi - kEpsilon));
  span.past_edge = span.end > pixel_count;
  if (span.end > pixel_count) span.end = pixel_count;
  if (span.first < 0) span.first = 0;
  return span;
}

double cells_along(int pixel_count, double resolution, double cell_m) {
  return std::ceil(static_cast<double>(pixel_count) * resolution / cell_m - kEpsilon);
}

void check_inputs(const OccupancyRaster& raster, double cell_m) {
  if (raster.width < 1 || raster.height < 1) {
    throw std::invalid_argument("raster must be at least 1x1 pixels, got " + std::to_string(raster.width) +
                                "x" + std::to_string(raster.height));
  }
  const auto expected = static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height);
  if (raster.pixels.size() != expected) {
    throw std::invalid_argument("raster of " + std::to_string(raster.width) + "x" +
                                std::to_string(raster.height) + " needs " + std::to_string(expected) +
                                " pixels, got " + std::to_string(raster.pixels.size()));
  }
  if (!(raster.resolution > 0.0) || !std::isfinite(raster.resolution)) {
    throw std::invalid_argument("raster resolution must be positive, got " +
                                std::to_string(raster.resolution));
  }
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw std::invalid_argument("coverage cell must be positive, got " + std::to_string(cell_m));
  }
}

}  // namespace

CoverageSize coverage_size(const OccupancyRaster& raster, double cell_m) {
  return {cells_along(raster.height, raster.resolution, cell_m),
          cells_along(raster.width, raster.resolution, cell_m)};
}

CellVerdict cell_verdict(const OccupancyRaster& raster, const MapFrame& frame, Cell cell,
                         bool unknown_is_free) {
  const double pixels_per_cell = frame.cell_m / raster.resolution;
  const long long from_bottom = frame.rows - 1 - cell.row;
  const PixelSpan xs = pixel_span(cell.col, pixels_per_cell, raster.width);
  const PixelSpan ys = pixel_span(from_bottom, pixels_per_cell, raster.height);
  if (xs.past_edge || ys.past_edge) return CellVerdict::kPastEdge;
  bool unknown = false;
  for (long long y = ys.first; y < ys.end; ++y) {
    for (long long x = xs.first; x < xs.end; ++x) {
      switch (raster.at(static_cast<int>(x), static_cast<int>(y))) {
        case PixelState::kFree: break;
        case PixelState::kOccupied: return CellVerdict::kOccupied;
        case PixelState::kUnknown: unknown = true; break;
      }
    }
  }
  return unknown && !unknown_is_free ? CellVerdict::kUnknown : CellVerdict::kFree;
}

CoverageMap resample(const OccupancyRaster& raster, double cell_m, bool unknown_is_free) {
  check_inputs(raster, cell_m);
  const CoverageSize size = coverage_size(raster, cell_m);
  if (size.rows < 1 || size.cols < 1 || size.rows * size.cols > static_cast<double>(INT_MAX)) {
    throw std::invalid_argument("coverage grid of " + std::to_string(size.rows) + "x" +
                                std::to_string(size.cols) + " cells does not fit");
  }
  MapFrame frame{cell_m, raster.origin, static_cast<int>(size.rows), static_cast<int>(size.cols)};
  std::vector<bool> blocked;
  blocked.reserve(static_cast<std::size_t>(frame.rows) * static_cast<std::size_t>(frame.cols));
  for (int row = 0; row < frame.rows; ++row) {
    for (int col = 0; col < frame.cols; ++col) {
      blocked.push_back(cell_verdict(raster, frame, {row, col}, unknown_is_free) != CellVerdict::kFree);
    }
  }
  return {Grid(frame.rows, frame.cols, std::move(blocked)), frame};
}

}  // namespace gridsweep
