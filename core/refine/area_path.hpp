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
/// first (1) or columns first (0), and the planner; kEither leaves either open.
struct PathVariant {
  enum class Kind { kAny, kCycles, kMatchedCycles, kRotationWalk };
  static constexpr int kEither = -1;
  int parity = kEither;
  int rows_first = kEither;
  Kind kind = Kind::kAny;  ///< kAny: cycles, plus the others when effort.walks
};

/// Every alignment, both join orders, every planner.
inline constexpr PathVariant kEveryVariant{
    .parity = PathVariant::kEither, .rows_first = PathVariant::kEither, .kind = PathVariant::Kind::kAny};

/// PathEffort::polish_kicks when the path is not polished.
inline constexpr int kNoPolish = -1;

/// How hard plan_area_path tries: the variants it may use, and whether
/// maximum matching and the rotation walk compete too.
struct PathEffort {
  PathVariant variant;
  bool walks = true;
  /// When above 0, a path that finishes within this time wins by fewer
  /// turns: robots that do not finish last can turn less for free.
  double turns_within = 0.0;
  /// Unless kNoPolish, the best path is then shortened by walk_polish with
  /// this many kicks (seeded by polish_seed).
  int polish_kicks = kNoPolish;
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

/// What plan_area_path plans: one sub-area of `grid` (grid indices,
/// connected, holding `start`) for a robot of `speed` at `turn_cost`.
struct AreaPathQuery {
  const Grid& grid;
  const std::vector<int>& cells;
  int start = 0;
  double turn_cost = 0.0;
  double speed = 1.0;
  PathEffort effort = {};
  /// Whether the answer lists every candidate weighed, so that a caller
  /// can pick among them again by another rule.
  bool keep_weighed = false;
  /// The polish's distance tables to reuse and keep; may be null.
  DistanceCache* tables = nullptr;
};

/// plan_area_path's answer.
struct AreaPath {
  CoveragePath path;
  PathVariant chosen;  ///< the variant that won
  /// When query.keep_weighed: every candidate before the polish, in the
  /// order they were weighed.
  std::vector<PathChoice> weighed;
};

/// The best coverage path the refinement knows for one sub-area, among
/// cycle merging with each allowed variant and a rotation walk over single
/// cells, with its redundant revisits cut. Works on the sub-area's bounding
/// box only, so its cost does not grow with the map.
AreaPath plan_area_path(const AreaPathQuery& query);

/// The candidate plan_area_path keeps among `weighed` (the first that no
/// later one beats by better_within at `turns_within`); null when empty.
const PathChoice* best_choice(const std::vector<PathChoice>& weighed, double turns_within);

/// plan_area_path's answer to `query` from `weighed`, the candidates a
/// query for these very cells weighed at the same variants and walks (its
/// other fields may differ): the best of them is rebuilt and polished as
/// there, without planning the others again. query.keep_weighed is ignored.
AreaPath plan_area_path_from(const AreaPathQuery& query, const std::vector<PathChoice>& weighed);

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
