#include "core/world/outline.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace gridsweep {

namespace {

// Outlines are traced on the lattice of cell corners: x = column of the
// corner, y = corner rows counted from the bottom, so that the map frame's
// counter-clockwise is the lattice's. Directions: 0 +x, 1 +y, 2 -x, 3 -y.
constexpr std::array<int, 4> kDx{1, 0, -1, 0};
constexpr std::array<int, 4> kDy{0, 1, 0, -1};

struct Corner {
  int x = 0;
  int y = 0;
  friend bool operator==(const Corner&, const Corner&) = default;
};

// A boundary edge with its region on the left.
struct Edge {
  Corner from;
  int dir = 0;
};

struct CornerEdges {
  std::uint8_t out = 0;   // bit d: an edge leaves this corner in direction d
  std::uint8_t used = 0;  // bit d: that edge is already on a ring
};

struct LatticeRing {
  std::vector<Corner> corners;  // turning corners only, not closed
  long long twice_area = 0;     // positive when counter-clockwise
  Edge first;
};

class RegionTracer {
 public:
  RegionTracer(int cols, const std::vector<Edge>& edges) : cols_(cols) {
    for (const Edge& edge : edges) at(edge.from).out |= static_cast<std::uint8_t>(1u << edge.dir);
  }

  bool used(const Edge& edge) { return (at(edge.from).used >> edge.dir) & 1u; }

  // The rings through `first`. At a corner where the region touches
  // itself diagonally the left-most turn is taken, so each ring hugs one
  // cell and two pieces that meet only there get rings of their own. A
  // walk can still come back to such a corner (a hole or an outer boundary
  // that meets itself there); it is cut there into simple rings.
  std::vector<LatticeRing> trace(const Edge& first) {
    std::vector<Edge> walk;
    Corner v = first.from;
    int d = first.dir;
    do {
      at(v).used |= static_cast<std::uint8_t>(1u << d);
      walk.push_back({v, d});
      v = {v.x + kDx[d], v.y + kDy[d]};
      d = next_dir(v, d);
    } while (!(v == first.from && d == first.dir));
    std::vector<LatticeRing> rings;
    for (const auto& loop : simple_loops(walk)) rings.push_back(turning_only(loop));
    return rings;
  }

 private:
  long long key(Corner c) const { return static_cast<long long>(c.y) * (cols_ + 1) + c.x; }
  CornerEdges& at(Corner c) { return corners_[key(c)]; }

  int next_dir(Corner v, int arriving) {
    const std::uint8_t out = at(v).out;
    for (int turn : {1, 0, 3}) {
      const int d = (arriving + turn) % 4;
      if ((out >> d) & 1u) return d;
    }
    return arriving;  // unreachable: every boundary corner has a way on
  }

  // The closed walk cut at every corner it passes twice: a corner seen
  // again closes the loop since its first visit, which is taken off, so
  // what is left stays free of repeats. Loops come out in the order they
  // close; a walk without repeats comes back whole, as it was traced.
  std::vector<std::vector<Edge>> simple_loops(const std::vector<Edge>& walk) const {
    std::vector<std::vector<Edge>> loops;
    std::vector<Edge> open;
    std::unordered_map<long long, std::size_t> open_at;
    for (const Edge& edge : walk) {
      const auto [seen, fresh] = open_at.try_emplace(key(edge.from), open.size());
      if (!fresh) {
        const auto start = open.begin() + static_cast<std::ptrdiff_t>(seen->second);
        for (auto it = start + 1; it != open.end(); ++it) open_at.erase(key(it->from));
        loops.emplace_back(start, open.end());
        open.erase(start, open.end());
      }
      open.push_back(edge);
    }
    loops.push_back(std::move(open));
    return loops;
  }

  static LatticeRing turning_only(const std::vector<Edge>& loop) {
    LatticeRing ring;
    ring.first = loop.front();
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (loop[i].dir != loop[(i + n - 1) % n].dir) ring.corners.push_back(loop[i].from);
    }
    const std::size_t m = ring.corners.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Corner a = ring.corners[i];
      const Corner b = ring.corners[(i + 1) % m];
      ring.twice_area += static_cast<long long>(a.x) * b.y - static_cast<long long>(b.x) * a.y;
    }
    return ring;
  }

  int cols_;
  std::unordered_map<long long, CornerEdges> corners_;
};

std::vector<std::vector<Edge>> boundary_edges(int rows, int cols, const std::vector<int>& owner,
                                              int regions) {
  std::vector<std::vector<Edge>> edges(static_cast<std::size_t>(regions));
  auto owner_at = [&](int row, int col) {
    if (row < 0 || row >= rows || col < 0 || col >= cols) return -1;
    return owner[static_cast<std::size_t>(row) * cols + col];
  };
  for (int row = 0; row < rows; ++row) {
    const int y = rows - 1 - row;
    for (int col = 0; col < cols; ++col) {
      const int o = owner_at(row, col);
      if (o < 0 || o >= regions) continue;
      auto& mine = edges[static_cast<std::size_t>(o)];
      if (owner_at(row + 1, col) != o) mine.push_back({{col, y}, 0});
      if (owner_at(row, col + 1) != o) mine.push_back({{col + 1, y}, 1});
      if (owner_at(row - 1, col) != o) mine.push_back({{col + 1, y + 1}, 2});
      if (owner_at(row, col - 1) != o) mine.push_back({{col, y + 1}, 3});
    }
  }
  return edges;
}

// Even-odd crossing test; the point is a cell centre (half-integer) and
// corners are integers, so no edge passes through it.
bool contains(const LatticeRing& ring, double px, double py) {
  bool inside = false;
  const std::size_t n = ring.corners.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Corner a = ring.corners[i];
    const Corner b = ring.corners[j];
    if ((a.y > py) != (b.y > py)) {
      const double x_cross =
          a.x + (py - a.y) * static_cast<double>(b.x - a.x) / static_cast<double>(b.y - a.y);
      if (px < x_cross) inside = !inside;
    }
  }
  return inside;
}

// The outer ring a hole lies in: the smallest one around the centre of the
// region cell on the left of the hole's first edge.
std::size_t outer_of(const LatticeRing& hole, const std::vector<LatticeRing>& outers) {
  if (outers.size() == 1) return 0;
  const int d = hole.first.dir;
  const int left = (d + 1) % 4;
  const double px = hole.first.from.x + 0.5 * (kDx[d] + kDx[left]);
  const double py = hole.first.from.y + 0.5 * (kDy[d] + kDy[left]);
  std::size_t best = 0;
  long long best_area = std::numeric_limits<long long>::max();
  for (std::size_t i = 0; i < outers.size(); ++i) {
    if (outers[i].twice_area < best_area && contains(outers[i], px, py)) {
      best = i;
      best_area = outers[i].twice_area;
    }
  }
  return best;
}

Ring to_map(const MapFrame& frame, const LatticeRing& ring) {
  const double c = std::cos(frame.origin.yaw);
  const double s = std::sin(frame.origin.yaw);
  Ring points;
  points.reserve(ring.corners.size() + 1);
  for (const Corner& corner : ring.corners) {
    const double x = corner.x * frame.cell_m;
    const double y = corner.y * frame.cell_m;
    points.push_back({frame.origin.x + c * x - s * y, frame.origin.y + s * x + c * y});
  }
  if (!points.empty()) points.push_back(points.front());
  return points;
}

std::vector<Polygon2D> region_polygons(const MapFrame& frame, const std::vector<Edge>& edges) {
  RegionTracer tracer(frame.cols, edges);
  std::vector<LatticeRing> outers;
  std::vector<LatticeRing> holes;
  for (const Edge& edge : edges) {
    if (tracer.used(edge)) continue;
    for (LatticeRing& ring : tracer.trace(edge))
      (ring.twice_area > 0 ? outers : holes).push_back(std::move(ring));
  }
  std::vector<Polygon2D> polygons;
  polygons.reserve(outers.size());
  for (const LatticeRing& outer : outers) polygons.push_back({to_map(frame, outer), {}});
  for (const LatticeRing& hole : holes) {
    if (outers.empty()) break;
    polygons[outer_of(hole, outers)].holes.push_back(to_map(frame, hole));
  }
  return polygons;
}

}  // namespace

std::vector<std::vector<Polygon2D>> region_outlines(const MapFrame& frame, const std::vector<int>& owner,
                                                    int regions) {
  if (frame.rows < 0 || frame.cols < 0 ||
      owner.size() != static_cast<std::size_t>(frame.rows) * static_cast<std::size_t>(frame.cols)) {
    throw std::invalid_argument("region_outlines: owner must hold rows * cols entries");
  }
  std::vector<std::vector<Polygon2D>> outlines;
  outlines.reserve(static_cast<std::size_t>(regions));
  for (const auto& edges : boundary_edges(frame.rows, frame.cols, owner, regions)) {
    outlines.push_back(region_polygons(frame, edges));
  }
  return outlines;
}

}  // namespace gridsweep
