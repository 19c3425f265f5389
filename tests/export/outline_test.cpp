// Sub-area outlines: polygons whose union is exactly a region's cells.
#include <cmath>
#include <optional>
#include <random>
#include <set>
#include <utility>

#include "core/world/outline.hpp"
#include "export_support.hpp"
#include "geometry_checks.hpp"

namespace gridsweep::api::testing {
namespace {

// Digits name regions, '.' is no region.
std::vector<int> owners(std::string_view ascii, MapFrame& frame) {
  const auto rows = ascii_rows(ascii);
  frame.rows = static_cast<int>(rows.size());
  frame.cols = static_cast<int>(rows.front().size());
  std::vector<int> owner;
  for (const auto& row : rows) {
    for (char ch : row) owner.push_back(ch == '.' ? -1 : ch - '0');
  }
  return owner;
}

// OGC simple rings: no corner twice, besides the closing one. Corners are
// compared after rounding to a micrometre, far below any cell size here.
::testing::AssertionResult rings_simple(const std::vector<Polygon2D>& polygons) {
  auto repeated = [](const Ring& ring) -> std::optional<Point2D> {
    std::set<std::pair<long long, long long>> seen;
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const auto key = std::pair{std::llround(ring[i].x * 1e6), std::llround(ring[i].y * 1e6)};
      if (!seen.insert(key).second) return ring[i];
    }
    return std::nullopt;
  };
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    std::vector<const Ring*> rings{&polygons[p].outer};
    for (const Ring& hole : polygons[p].holes) rings.push_back(&hole);
    for (std::size_t k = 0; k < rings.size(); ++k) {
      if (auto corner = repeated(*rings[k])) {
        return ::testing::AssertionFailure() << "polygon " << p << (k == 0 ? " outer ring" : " hole")
                                             << " passes (" << corner->x << ", " << corner->y << ") twice";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Each cell centre lies in its own region's polygons once and in no
// other's; each region's area is its cells' area.
::testing::AssertionResult outlines_cover_exactly(const MapFrame& frame, const std::vector<int>& owner,
                                                  int regions) {
  const auto outlines = region_outlines(frame, owner, regions);
  std::vector<int> cells(static_cast<std::size_t>(regions), 0);
  for (int row = 0; row < frame.rows; ++row) {
    for (int col = 0; col < frame.cols; ++col) {
      const int mine = owner[static_cast<std::size_t>(row * frame.cols + col)];
      if (mine >= 0) ++cells[static_cast<std::size_t>(mine)];
      const Point2D centre = cell_centre(frame, {row, col});
      for (int r = 0; r < regions; ++r) {
        const int count = covering_count(outlines[static_cast<std::size_t>(r)], centre);
        if (count != (r == mine ? 1 : 0)) {
          return ::testing::AssertionFailure() << "cell [" << row << ", " << col << "] of region " << mine
                                               << " lies in " << count << " polygons of region " << r;
        }
      }
    }
  }
  for (int r = 0; r < regions; ++r) {
    const auto& polygons = outlines[static_cast<std::size_t>(r)];
    if (auto simple = rings_simple(polygons); !simple) return simple << " (region " << r << ")";
    const double expected = cells[static_cast<std::size_t>(r)] * frame.cell_m * frame.cell_m;
    if (std::abs(polygons_area(polygons) - expected) > 1e-6)
      return ::testing::AssertionFailure()
             << "region " << r << " has area " << polygons_area(polygons) << ", its cells " << expected;
    if (auto formed = well_formed(polygons); !formed) return formed << " (region " << r << ")";
  }
  return ::testing::AssertionSuccess();
}

TEST(Outline, OfARingOfCellsIsOnePolygonWithAHole) {
  MapFrame frame{1.0, {}, 0, 0};
  const auto owner = owners(R"(
00000
0...0
00000
)",
                            frame);
  const auto outlines = region_outlines(frame, owner, 1);
  ASSERT_EQ(outlines.size(), 1u);
  ASSERT_EQ(outlines[0].size(), 1u);
  EXPECT_EQ(outlines[0][0].outer.size(), 5u);
  ASSERT_EQ(outlines[0][0].holes.size(), 1u);
  EXPECT_EQ(outlines[0][0].holes[0].size(), 5u);
  EXPECT_DOUBLE_EQ(polygons_area(outlines[0]), 12.0);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 1));
}

TEST(Outline, SplitsAtADiagonalPinch) {
  MapFrame frame{0.5, {}, 0, 0};
  const auto owner = owners(R"(
0.
.0
)",
                            frame);
  const auto outlines = region_outlines(frame, owner, 1);
  EXPECT_EQ(outlines[0].size(), 2u);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 1));
}

// Region cells diagonal at corner (2, 1), one of them next to a hole: the
// hole touches the outer ring there instead of being folded into it.
TEST(Outline, LetsAHoleTouchTheOuterRingAtACorner) {
  MapFrame frame{1.0, {}, 0, 0};
  const auto owner = owners(R"(
000
0.0
00.
)",
                            frame);
  const auto outlines = region_outlines(frame, owner, 1);
  ASSERT_EQ(outlines[0].size(), 1u);
  const Polygon2D& polygon = outlines[0][0];
  EXPECT_EQ(polygon.outer.size(), 7u);
  ASSERT_EQ(polygon.holes.size(), 1u);
  EXPECT_EQ(polygon.holes[0].size(), 5u);
  EXPECT_DOUBLE_EQ(signed_area(polygon.outer), 8.0);
  EXPECT_DOUBLE_EQ(signed_area(polygon.holes[0]), -1.0);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 1));
}

// Two hole cells diagonal to each other: two holes sharing a corner, not
// one ring in the shape of an eight.
TEST(Outline, SplitsAHoleThatTouchesItselfAtACorner) {
  MapFrame frame{1.0, {}, 0, 0};
  const auto owner = owners(R"(
0000
0.00
00.0
0000
)",
                            frame);
  const auto outlines = region_outlines(frame, owner, 1);
  ASSERT_EQ(outlines[0].size(), 1u);
  ASSERT_EQ(outlines[0][0].holes.size(), 2u);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 1));
}

TEST(Outline, KeepsAnIslandInsideAHoleApart) {
  MapFrame frame{1.0, {2.0, -3.0, 0.0}, 0, 0};
  const auto owner = owners(R"(
0000000
0.....0
0.000.0
0.0.0.0
0.000.0
0.....0
0000000
)",
                            frame);
  const auto outlines = region_outlines(frame, owner, 1);
  ASSERT_EQ(outlines[0].size(), 2u);
  EXPECT_EQ(outlines[0][0].holes.size() + outlines[0][1].holes.size(), 2u);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 1));
}

TEST(Outline, DrawsSeveralRegionsSideBySide) {
  MapFrame frame{0.25, {-1.0, 4.0, 0.0}, 0, 0};
  const auto owner = owners(R"(
0001122
0.01122
0001.22
3333222
)",
                            frame);
  EXPECT_TRUE(outlines_cover_exactly(frame, owner, 4));
}

// Random labels make every pinch, hole and island there is; the frame is
// rotated and shifted.
TEST(Outline, CoversExactlyOnSeededRandomRegions) {
  std::mt19937 engine(9);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 1 + static_cast<int>(engine() % 12);
    const int cols = 1 + static_cast<int>(engine() % 12);
    const int regions = 1 + static_cast<int>(engine() % 4);
    const double yaw = -3.0 + 0.1 * trial;
    const MapFrame frame{0.05 + 0.1 * (trial % 7), {1.5 * (trial % 3), -2.0, yaw}, rows, cols};
    std::vector<int> owner;
    for (int i = 0; i < rows * cols; ++i) owner.push_back(static_cast<int>(engine() % (regions + 1)) - 1);
    EXPECT_TRUE(outlines_cover_exactly(frame, owner, regions)) << "trial " << trial;
  }
}

TEST(Outline, RefusesAnOwnerGridOfTheWrongSize) {
  EXPECT_THROW(region_outlines(MapFrame{1.0, {}, 2, 2}, {0, 0, 0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gridsweep::api::testing
