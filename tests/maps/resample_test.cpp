// Resampling a robot map to coverage cells: a cell is free only when every
// pixel under it is free; cells that reach past the map's edge are blocked;
// coverage cells need not be a multiple of the pixel. Maps are drawn as
// ASCII, top row first: '.' free, '#' occupied, '?' unknown.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/world/occupancy.hpp"
#include "tests/support/drawn_map.hpp"

namespace gridsweep {
namespace {

using testing_support::drawing_rows;

OccupancyRaster raster_of(std::string_view ascii, double resolution, Pose2D origin = {}) {
  const auto lines = drawing_rows(ascii);
  OccupancyRaster raster{
      static_cast<int>(lines.front().size()), static_cast<int>(lines.size()), resolution, origin, {}};
  // The drawing's first line is the top; the raster's row 0 is the bottom.
  for (auto line = lines.rbegin(); line != lines.rend(); ++line) {
    for (char ch : *line) {
      raster.pixels.push_back(ch == '.'   ? PixelState::kFree
                              : ch == '#' ? PixelState::kOccupied
                                          : PixelState::kUnknown);
    }
  }
  return raster;
}

std::vector<std::string> drawing(const Grid& grid) {
  std::vector<std::string> out;
  for (int row = 0; row < grid.rows(); ++row) {
    std::string line;
    for (int col = 0; col < grid.cols(); ++col) line += grid.is_free(Cell{row, col}) ? '.' : '#';
    out.push_back(line);
  }
  return out;
}

TEST(Resample, OnePixelPerCellKeepsTheMapAndPutsRowZeroOnTop) {
  const auto raster = raster_of(R"(
.#.?
....
#...)",
                                0.05, {1.0, 2.0, 0.3});
  const CoverageMap map = resample(raster, 0.05, false);
  EXPECT_EQ(drawing(map.grid), drawing_rows(R"(
.#.#
....
#...)"));
  EXPECT_EQ(map.frame.rows, 3);
  EXPECT_EQ(map.frame.cols, 4);
  EXPECT_DOUBLE_EQ(map.frame.cell_m, 0.05);
  EXPECT_DOUBLE_EQ(map.frame.origin.x, 1.0);
  EXPECT_DOUBLE_EQ(map.frame.origin.y, 2.0);
  EXPECT_DOUBLE_EQ(map.frame.origin.yaw, 0.3);
  EXPECT_EQ(drawing(resample(raster, 0.05, true).grid), drawing_rows(R"(
.#..
....
#...)"));
}

TEST(Resample, ACellIsFreeOnlyWhenEveryPixelUnderItIsFree) {
  const auto raster = raster_of(R"(
....?...
........
......#.
........)",
                                0.1);
  EXPECT_EQ(drawing(resample(raster, 0.2, false).grid), drawing_rows(R"(
..#.
...#)"));
  EXPECT_EQ(drawing(resample(raster, 0.2, true).grid), drawing_rows(R"(
....
...#)"));
}

TEST(Resample, PartialCellsAtTheEdgesAreBlocked) {
  // 5x3 pixels of 0.1 m under 0.2 m cells: 3 cols and 2 rows, the last col
  // and the top row reach past the map.
  const auto raster = raster_of(R"(
.....
.....
.....)",
                                0.1);
  const CoverageMap map = resample(raster, 0.2, false);
  EXPECT_EQ(drawing(map.grid), drawing_rows(R"(
###
..#)"));
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 0}, false), CellVerdict::kPastEdge);
  EXPECT_EQ(cell_verdict(raster, map.frame, {1, 2}, false), CellVerdict::kPastEdge);
  EXPECT_EQ(cell_verdict(raster, map.frame, {1, 1}, false), CellVerdict::kFree);
}

TEST(Resample, CellsThatAreNotAMultipleOfThePixelShareTheirBorderPixels) {
  // 0.25 m cells over 0.1 m pixels: cell 0 spans pixels 0-2 (pixel 2 only
  // half), cell 1 pixels 2-4; cell 2 would reach 0.75 m, past the 0.6 m map.
  const auto inside_one = raster_of(R"(
......
....#.
......
......
......
......)",
                                    0.1);
  EXPECT_EQ(drawing(resample(inside_one, 0.25, false).grid), drawing_rows(R"(
###
.##
..#)"));
  const auto shared = raster_of(R"(
......
......
......
......
......
..#...)",
                                0.1);
  EXPECT_EQ(drawing(resample(shared, 0.25, false).grid), drawing_rows(R"(
###
..#
###)"));
}

TEST(Resample, RoundingDoesNotPutAPixelUnderTheNextCell) {
  // 0.3 / 0.1 is 2.9999999999999996 in floating point: cells of three
  // pixels must still not touch the fourth, and 0.9 m over 0.3 m cells is
  // three whole cells, not a fourth partial one.
  const auto raster = raster_of(R"(
...#.....
.........
.........)",
                                0.1);
  const CoverageMap map = resample(raster, 0.3, false);
  EXPECT_EQ(drawing(map.grid), drawing_rows(R"(
.#.)"));
  EXPECT_EQ(map.frame.cols, 3);
  EXPECT_EQ(map.frame.rows, 1);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 0}, false), CellVerdict::kFree);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 1}, false), CellVerdict::kOccupied);
}

TEST(Resample, CellsSmallerThanAPixelSplitIt) {
  const auto raster = raster_of(R"(
.#
..)",
                                0.2);
  EXPECT_EQ(drawing(resample(raster, 0.1, false).grid), drawing_rows(R"(
..##
..##
....
....)"));
}

TEST(Resample, VerdictsSayWhyACellIsBlocked) {
  const auto raster = raster_of(R"(
.?#.)",
                                1.0);
  const CoverageMap map = resample(raster, 1.0, false);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 0}, false), CellVerdict::kFree);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 1}, false), CellVerdict::kUnknown);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 1}, true), CellVerdict::kFree);
  EXPECT_EQ(cell_verdict(raster, map.frame, {0, 2}, false), CellVerdict::kOccupied);
}

TEST(Resample, RefusesInvalidInput) {
  auto raster = raster_of(R"(
..)",
                          0.1);
  EXPECT_THROW(resample(raster, 0.0, false), std::invalid_argument);
  EXPECT_THROW(resample(raster, std::nan(""), false), std::invalid_argument);
  raster.pixels.pop_back();
  EXPECT_THROW(resample(raster, 0.1, false), std::invalid_argument);
}

// ---- the rule on seeded random maps, against a brute-force oracle --------

// Geometry done the slow way: the overlap of a pixel's and a cell's squares.
double overlap(double a_lo, double a_hi, double b_lo, double b_hi) {
  return std::max(0.0, std::min(a_hi, b_hi) - std::max(a_lo, b_lo));
}

::testing::AssertionResult follows_the_rule(const OccupancyRaster& raster, double cell_m,
                                            bool unknown_is_free) {
  const CoverageMap map = resample(raster, cell_m, unknown_is_free);
  const double width_m = raster.width * raster.resolution;
  const double height_m = raster.height * raster.resolution;
  const double tiny = 1e-4 * std::min(raster.resolution, cell_m);
  if (map.frame.cols * cell_m < width_m - tiny || (map.frame.cols - 1) * cell_m >= width_m - tiny ||
      map.frame.rows * cell_m < height_m - tiny || (map.frame.rows - 1) * cell_m >= height_m - tiny) {
    return ::testing::AssertionFailure()
           << map.frame.rows << "x" << map.frame.cols << " cells do not just cover the map";
  }
  for (int row = 0; row < map.frame.rows; ++row) {
    for (int col = 0; col < map.frame.cols; ++col) {
      const double x0 = col * cell_m;
      const double y0 = (map.frame.rows - 1 - row) * cell_m;
      bool expect_free = x0 + cell_m <= width_m + tiny && y0 + cell_m <= height_m + tiny;
      for (int y = 0; y < raster.height && expect_free; ++y) {
        for (int x = 0; x < raster.width && expect_free; ++x) {
          const double ox = overlap(x * raster.resolution, (x + 1) * raster.resolution, x0, x0 + cell_m);
          const double oy = overlap(y * raster.resolution, (y + 1) * raster.resolution, y0, y0 + cell_m);
          if (ox <= tiny || oy <= tiny) continue;
          const PixelState s = raster.at(x, y);
          if (s == PixelState::kOccupied || (s == PixelState::kUnknown && !unknown_is_free))
            expect_free = false;
        }
      }
      if (map.grid.is_free(Cell{row, col}) != expect_free) {
        return ::testing::AssertionFailure()
               << "cell [" << row << ", " << col << "] is " << (expect_free ? "blocked" : "free")
               << " but the pixels under it say " << (expect_free ? "free" : "blocked");
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Resample, EveryCellFollowsTheRuleOnRandomMaps) {
  std::mt19937 random(2026);
  const double pixel_sizes[] = {0.05, 0.1, 0.3};
  const double cell_factors[] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 0.7, 4.3};
  int maps = 0;
  for (int seed = 0; seed < 20; ++seed) {
    OccupancyRaster raster{static_cast<int>(3 + random() % 20),
                           static_cast<int>(3 + random() % 20),
                           pixel_sizes[random() % 3],
                           {},
                           {}};
    for (int i = 0; i < raster.width * raster.height; ++i) {
      const auto r = random() % 20;
      raster.pixels.push_back(r == 0   ? PixelState::kOccupied
                              : r == 1 ? PixelState::kUnknown
                                       : PixelState::kFree);
    }
    for (double factor : cell_factors) {
      for (bool unknown_is_free : {false, true}) {
        EXPECT_TRUE(follows_the_rule(raster, factor * raster.resolution, unknown_is_free))
            << raster.width << "x" << raster.height << " pixels of " << raster.resolution << " m, cells of "
            << factor * raster.resolution << " m";
        ++maps;
      }
    }
  }
  EXPECT_EQ(maps, 320);
}

// ---- metres -> cell -> metres ---------------------------------------------

TEST(MapFrameRoundTrip, EveryCellCentreSnapsBackToItsCell) {
  for (double yaw : {0.0, 0.7, -2.5, 3.14159}) {
    const MapFrame frame{0.35, {-4.0, 12.5, yaw}, 7, 9};
    for (int row = 0; row < frame.rows; ++row) {
      for (int col = 0; col < frame.cols; ++col) {
        const Cell cell{row, col};
        const Point2D centre = cell_centre(frame, cell);
        const auto back = cell_at(frame, centre);
        ASSERT_TRUE(back.has_value()) << "yaw " << yaw << ", cell " << to_string(cell);
        EXPECT_EQ(*back, cell) << "yaw " << yaw;
        const UnboundedCell unbounded = unbounded_cell(frame, centre);
        EXPECT_EQ(unbounded.row, row);
        EXPECT_EQ(unbounded.col, col);
      }
    }
  }
}

TEST(MapFrameRoundTrip, APointSnapsToTheCellWhoseCentreIsNearest) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const MapFrame frame{0.5, {3.0, -1.0, 0.9}, 10, 6};
  const double half_diagonal = frame.cell_m * std::sqrt(0.5);
  for (int i = 0; i < 2000; ++i) {
    // A point in the grid's own axes, placed in the map by the origin's pose.
    const double lx = unit(random) * frame.cols * frame.cell_m;
    const double ly = unit(random) * frame.rows * frame.cell_m;
    const Point2D p{frame.origin.x + std::cos(0.9) * lx - std::sin(0.9) * ly,
                    frame.origin.y + std::sin(0.9) * lx + std::cos(0.9) * ly};
    const auto cell = cell_at(frame, p);
    ASSERT_TRUE(cell.has_value());
    EXPECT_EQ(cell->col, static_cast<int>(lx / frame.cell_m));
    EXPECT_EQ(cell->row, frame.rows - 1 - static_cast<int>(ly / frame.cell_m));
    const Point2D centre = cell_centre(frame, *cell);
    EXPECT_LE(std::hypot(centre.x - p.x, centre.y - p.y), half_diagonal + 1e-9);
  }
}

}  // namespace
}  // namespace gridsweep
