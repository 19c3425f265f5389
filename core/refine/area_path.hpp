#pragma once

#include <cstdint>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/grid.hpp"
#include "core/refine/walk_polish.hpp"

namespace gridsweep::refine_detail {

/// What a path costs a robot: (length + turn_cost * turns) / speed.
struct PathCost {
  int length = 0;
  int turns = 0;
  double time = 0.0;
};

PathCost cost_of(const CoveragePath& path, double turn_cost, double speed);

/// True when a is the better path: it finishes sooner, then turns less,
/// then is shorter.
bool better(const PathCost& a, const PathCost& b);

/// One way of planning: the block alignment (2 * row parity + column
/// parity of the blocks' top-left cells), whether cycles join along rows
/// first (1) or columns first (0), and the planner; -1 leaves either open.
struct PathVariant {
  enum class Kind { kAny, kCycles, kMatchedCycles, kRotationWalk };
  int parity = -1;
  int rows_first = -1;
  Kind kind = Kind::kAny;  ///< kAny: cycles, plus the others when effort.walks
};

/// How hard plan_area_path tries: the variants it may use, and whether
/// maximum matching and the rotation walk compete too.
struct PathEffort {
  PathVariant variant;
  bool walks = true;
  /// When above 0, a path that finishes within this time wins by fewer
  /// turns: robots that do not finish last can turn less for free.
  double turns_within = 0.0;
  /// When 0 or more, the best path is then shortened by walk_polish with
  /// this many kicks (seeded by polish_seed).
  int polish_kicks = -1;
  std::uint64_t polish_seed = 1;
};

/// One candidate plan_area_path weighed: its cost, and enough to make it
/// again (rebuilt_area_path) without weighing the others.
struct PathChoice {
  PathCost cost;
  PathVariant variant;  ///< a single variant: parity, rows_first and kind all set
  int way = 0;          ///< which of the variant's walks (cycle merging gives two)
};

/// better(), except that below `turns_within` (when above 0) turns come first.
bool better_within(const PathCost& a, const PathCost& b, double turns_within);

/// The best coverage path the refinement knows for one sub-area (grid
/// indices of `grid`, connected, holding start), among cycle merging with
/// each allowed variant and a rotation walk over single cells, with its
/// redundant revisits cut. Works on the sub-area's bounding box only, so
/// its cost does not grow with the map. `chosen` receives the variant
/// that won; `weighed` (when given) every candidate before the polish, in
/// the order they were weighed, so that a caller can pick among them
/// again by another rule; `tables` (when given) the polish's distance
/// tables to reuse and keep.
CoveragePath plan_area_path(const Grid& grid, const std::vector<int>& cells, int start, double turn_cost,
                            double speed, const PathEffort& effort = {}, PathVariant* chosen = nullptr,
                            std::vector<PathChoice>* weighed = nullptr, DistanceCache* tables = nullptr);

/// The candidate plan_area_path keeps among `weighed` (the first that no
/// later one beats by better_within at `turns_within`); null when empty.
const PathChoice* best_choice(const std::vector<PathChoice>& weighed, double turns_within);

/// plan_area_path's answer at `effort` from `weighed`, the candidates a
/// call for these very cells weighed at the same variants and walks (its
/// other fields may differ): the best of them is rebuilt and polished as
/// there, without planning the others again.
CoveragePath plan_area_path_from(const Grid& grid, const std::vector<int>& cells, int start, double turn_cost,
                                 double speed, const PathEffort& effort,
                                 const std::vector<PathChoice>& weighed, PathVariant* chosen = nullptr,
                                 DistanceCache* tables = nullptr);

/// The path of `choice`, weighed by plan_area_path for these very cells and
/// start: only that candidate is planned.
CoveragePath rebuilt_area_path(const Grid& grid, const std::vector<int>& cells, int start,
                               const PathChoice& choice);

/// The sub-area's path rebuilt by repair_walk from `before`, its path
/// before cells moved in or out; empty when the sub-area is too large for
/// it (the caller plans from scratch then).
CoveragePath repaired_area_path(const Grid& grid, const std::vector<int>& cells, int start,
                                const CoveragePath& before, const PolishEffort& effort,
                                DistanceCache* tables = nullptr);

}  // namespace gridsweep::refine_detail
