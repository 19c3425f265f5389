#include "core/refine/area_path.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <stdexcept>

#include "core/metrics.hpp"
#include "core/refine/local_area.hpp"

namespace gridsweep::refine_detail {

LocalArea crop(const Grid& grid, const std::vector<int>& cells, int start, int pad_row, int pad_col) {
  int min_row = std::numeric_limits<int>::max();
  int min_col = min_row;
  int max_row = -1;
  int max_col = -1;
  for (int i : cells) {
    const Cell c = grid.cell(i);
    min_row = std::min(min_row, c.row);
    min_col = std::min(min_col, c.col);
    max_row = std::max(max_row, c.row);
    max_col = std::max(max_col, c.col);
  }
  const int row0 = min_row - pad_row;
  const int col0 = min_col - pad_col;
  const int rows = max_row - row0 + 1;
  const int cols = max_col - col0 + 1;
  std::vector<bool> blocked(static_cast<std::size_t>(rows * cols), true);
  std::vector<int> local;
  local.reserve(cells.size());
  for (int i : cells) {
    const Cell c = grid.cell(i);
    const int j = (c.row - row0) * cols + (c.col - col0);
    blocked[static_cast<std::size_t>(j)] = false;
    local.push_back(j);
  }
  // Callers mostly pass the cells ascending, which keeps them ascending here.
  if (!std::is_sorted(local.begin(), local.end())) std::sort(local.begin(), local.end());
  const Cell s = grid.cell(start);
  const int local_start = (s.row - row0) * cols + (s.col - col0);
  return LocalArea{Grid(rows, cols, std::move(blocked)), row0, col0, std::move(local), local_start};
}

namespace {

/// Drops visits that cover nothing new: a spike A-B-A whose B is visited
/// elsewhere too becomes A, and a tail of cells seen before is cut (a path
/// need not return anywhere).
void cut_revisits(std::vector<int>& path, int cell_count) {
  std::vector<int> visits(static_cast<std::size_t>(cell_count), 0);
  for (int c : path) ++visits[static_cast<std::size_t>(c)];
  // The kept visits are compacted to the front of the path itself: there
  // are never more of them than visits read.
  std::size_t kept = 0;
  auto count_of = [&](std::size_t k) -> int& { return visits[static_cast<std::size_t>(path[k])]; };
  for (std::size_t read = 0; read < path.size(); ++read) {
    path[kept++] = path[read];
    while (kept >= 3 && path[kept - 1] == path[kept - 3] && count_of(kept - 2) > 1) {
      --count_of(kept - 1);
      --count_of(kept - 2);
      kept -= 2;
    }
  }
  while (kept > 1 && count_of(kept - 1) > 1) {
    --count_of(kept - 1);
    --kept;
  }
  path.resize(kept);
}

/// A Hamiltonian-path heuristic on the cell graph (Posa's rotation and
/// extension): extend the path's end to the unvisited neighbour with the
/// fewest unvisited neighbours (Warnsdorff's rule; a straight step gets
/// `straight_bonus` off its count, which trades dead ends for turns); when
/// the end is stuck, rotate: for a path cell v next to the end, reverse
/// the part after v so that another cell becomes the end, and extend from
/// there. Only when a few rotations fail does it walk back (revisiting) to
/// the nearest unvisited cell. The start never moves, as rotations reverse
/// suffixes only.
class RotationWalk {
 public:
  RotationWalk(const LocalArea& area, double straight_bonus, std::uint64_t seed)
      : area_(area),
        straight_bonus_(straight_bonus),
        rng_state_(seed * 0x9E3779B97F4A7C15ULL + 1),
        visited_(static_cast<std::size_t>(area.grid.size()), 0),
        position_(static_cast<std::size_t>(area.grid.size()), -1),
        stamp_(static_cast<std::size_t>(area.grid.size()), 0),
        parent_(static_cast<std::size_t>(area.grid.size()), -1) {}

  std::vector<int> run() {
    append(area_.start);
    left_ = area_.cells.size() - 1;
    while (left_ > 0) {
      if (extend()) continue;
      if (rotate_until_free()) continue;
      const std::vector<int> hop = walk_to_unvisited(path_.back());
      for (int c : hop) append(c);
    }
    return path_;
  }

 private:
  static constexpr int kRotationTries = 12;

  bool unvisited(int c) const { return visited_[static_cast<std::size_t>(c)] == 0; }

  void append(int c) {
    if (unvisited(c)) {
      visited_[static_cast<std::size_t>(c)] = 1;
      if (!path_.empty()) --left_;
    }
    position_[static_cast<std::size_t>(c)] = static_cast<int>(path_.size());
    path_.push_back(c);
  }

  int unvisited_degree(int c) const {
    std::array<int, 4> next{};
    const int n = area_.grid.free_neighbours(c, next);
    int d = 0;
    for (int k = 0; k < n; ++k) d += unvisited(next[static_cast<std::size_t>(k)]) ? 1 : 0;
    return d;
  }

  bool has_unvisited_neighbour(int c) const { return unvisited_degree(c) > 0; }

  bool extend() {
    const int current = path_.back();
    const int previous = path_.size() >= 2 ? path_[path_.size() - 2] : -1;
    std::array<int, 4> next{};
    const int n = area_.grid.free_neighbours(current, next);
    int best = -1;
    double best_score = 1e9;
    for (int k = 0; k < n; ++k) {
      const int j = next[static_cast<std::size_t>(k)];
      if (!unvisited(j)) continue;
      const bool straight = previous >= 0 && j - current == current - previous;
      const double score = unvisited_degree(j) - (straight ? straight_bonus_ : 0.0);
      if (score < best_score) {
        best = j;
        best_score = score;
      }
    }
    if (best < 0) return false;
    append(best);
    return true;
  }

  std::uint64_t next_random() {
    rng_state_ ^= rng_state_ << 13;
    rng_state_ ^= rng_state_ >> 7;
    rng_state_ ^= rng_state_ << 17;
    return rng_state_;
  }

  /// Reverses the path after position i, so that path_[i + 1] becomes the end.
  void reverse_after(std::size_t i) {
    std::reverse(path_.begin() + static_cast<std::ptrdiff_t>(i) + 1, path_.end());
    for (std::size_t k = i + 1; k < path_.size(); ++k)
      position_[static_cast<std::size_t>(path_[k])] = static_cast<int>(k);
  }

  /// Rotations from the stuck end, a few at random, until the end has an
  /// unvisited neighbour; false (path unchanged in length) if none does.
  bool rotate_until_free() {
    for (int t = 0; t < kRotationTries; ++t) {
      const int end = path_.back();
      std::array<int, 4> next{};
      const int n = area_.grid.free_neighbours(end, next);
      std::array<int, 4> pivots{};
      int count = 0;
      for (int k = 0; k < n; ++k) {
        const int v = next[static_cast<std::size_t>(k)];
        const int at = position_[static_cast<std::size_t>(v)];
        // v must lie on the path, not just before the end; the cell after
        // it becomes the new end.
        if (at >= 0 && static_cast<std::size_t>(at) + 2 < path_.size() &&
            path_[static_cast<std::size_t>(at)] == v) {
          pivots[static_cast<std::size_t>(count++)] = at;
        }
      }
      if (count == 0) return false;
      // Prefer a pivot whose new end can extend; else rotate at random.
      int chosen = -1;
      for (int k = 0; k < count && chosen < 0; ++k) {
        if (has_unvisited_neighbour(
                path_[static_cast<std::size_t>(pivots[static_cast<std::size_t>(k)]) + 1])) {
          chosen = pivots[static_cast<std::size_t>(k)];
        }
      }
      const bool found = chosen >= 0;
      if (!found)
        chosen = pivots[static_cast<std::size_t>(next_random() % static_cast<std::uint64_t>(count))];
      reverse_after(static_cast<std::size_t>(chosen));
      if (found) return true;
    }
    return false;
  }

  std::vector<int> walk_to_unvisited(int source) {
    ++epoch_;
    std::deque<int> queue{source};
    stamp_[static_cast<std::size_t>(source)] = epoch_;
    std::array<int, 4> next{};
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      if (unvisited(i)) {
        std::vector<int> hop;
        for (int v = i; v != source; v = parent_[static_cast<std::size_t>(v)]) hop.push_back(v);
        std::reverse(hop.begin(), hop.end());
        return hop;
      }
      const int n = area_.grid.free_neighbours(i, next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (stamp_[static_cast<std::size_t>(j)] != epoch_) {
          stamp_[static_cast<std::size_t>(j)] = epoch_;
          parent_[static_cast<std::size_t>(j)] = i;
          queue.push_back(j);
        }
      }
    }
    throw std::logic_error("refine: a sub-area is not connected");
  }

  const LocalArea& area_;
  double straight_bonus_;
  std::uint64_t rng_state_;
  std::vector<char> visited_;
  std::vector<int> position_;  ///< last position of each cell on the path
  std::vector<int> stamp_;
  int epoch_ = 0;
  std::vector<int> parent_;
  std::vector<int> path_;
  std::size_t left_ = 0;
};

/// The path's cells that lie in the area, as local indices, in order.
std::vector<int> to_local(const LocalArea& area, const CoveragePath& path) {
  std::vector<int> out;
  out.reserve(path.cells.size());
  for (const Cell c : path.cells) {
    const Cell local{c.row - area.row0, c.col - area.col0};
    if (area.grid.contains(local) && area.grid.is_free(local)) out.push_back(area.grid.index(local));
  }
  return out;
}

/// What a path of `length` cells and `turns` turns costs a robot.
PathCost cost_from(int length, int turns, double turn_cost, double speed) {
  return {length, turns, (length + turn_cost * turns) / speed};
}

/// cost_of() of the walk once converted to grid cells, without converting it.
PathCost local_cost(const std::vector<int>& walk, double turn_cost, double speed) {
  return cost_from(static_cast<int>(walk.size()), walk_turns(walk), turn_cost, speed);
}

CoveragePath to_global(const LocalArea& area, const std::vector<int>& local) {
  CoveragePath path;
  path.cells.reserve(local.size());
  for (int i : local) path.cells.push_back(area.to_global(area.grid.cell(i)));
  return path;
}

}  // namespace

PathCost cost_of(const CoveragePath& path, double turn_cost, double speed) {
  return cost_from(static_cast<int>(path.cells.size()), count_turns(path), turn_cost, speed);
}

bool better(const PathCost& a, const PathCost& b) {
  constexpr double kEps = 1e-9;
  if (a.time < b.time - kEps) return true;
  if (a.time > b.time + kEps) return false;
  if (a.turns != b.turns) return a.turns < b.turns;
  return a.length < b.length;
}

bool better_within(const PathCost& a, const PathCost& b, double turns_within) {
  constexpr double kEps = 1e-9;
  if (turns_within > 0.0) {
    const bool a_fits = a.time <= turns_within + kEps;
    const bool b_fits = b.time <= turns_within + kEps;
    if (a_fits != b_fits) return a_fits;
    if (a_fits && a.turns != b.turns) return a.turns < b.turns;
  }
  return better(a, b);
}

namespace {

/// Every candidate of plan_area_path at `effort`, in the order it weighs
/// them: visit(area, local walk, variant, which of the variant's walks).
template <typename Visit>
void for_each_candidate(const Grid& grid, const std::vector<int>& cells, int start, const PathEffort& effort,
                        Visit visit) {
  int min_row = grid.rows();
  int min_col = grid.cols();
  for (int i : cells) {
    min_row = std::min(min_row, grid.cell(i).row);
    min_col = std::min(min_col, grid.cell(i).col);
  }
  using Kind = PathVariant::Kind;
  const Kind kind = effort.variant.kind;
  const bool any = kind == Kind::kAny;
  auto visit_all = [&](const LocalArea& area, std::array<std::vector<int>, 2> walks,
                       const PathVariant& variant) {
    for (std::size_t way = 0; way < walks.size(); ++way)
      visit(area, std::move(walks[way]), variant, static_cast<int>(way));
  };
  for (int parity = 0; parity < 4; ++parity) {
    if (effort.variant.parity != PathVariant::kEither && parity != effort.variant.parity) continue;
    // Blocks start on global rows of parity / 2 and columns of parity % 2.
    const int pad_row = ((min_row - parity / 2) % 2 + 2) % 2;
    const int pad_col = ((min_col - parity % 2) % 2 + 2) % 2;
    const LocalArea area = crop(grid, cells, start, pad_row, pad_col);
    for (int rows_first = 1; rows_first >= 0; --rows_first) {
      if (effort.variant.rows_first != PathVariant::kEither && rows_first != effort.variant.rows_first)
        continue;
      if (any || kind == Kind::kCycles)
        visit_all(area, cycle_cover_walks(area, rows_first == 1, false), {parity, rows_first, Kind::kCycles});
      if ((any && effort.walks) || kind == Kind::kMatchedCycles)
        visit_all(area, cycle_cover_walks(area, rows_first == 1, true),
                  {parity, rows_first, Kind::kMatchedCycles});
    }
    const bool first_parity = parity == std::max(effort.variant.parity, 0);
    if (first_parity && ((any && effort.walks) || kind == Kind::kRotationWalk))
      visit(area, RotationWalk(area, 0.5, 2).run(),
            PathVariant{parity, PathVariant::kEither, Kind::kRotationWalk}, 0);
  }
}

/// The best candidate so far of plan_area_path, and how it is weighed.
struct BestPath {
  CoveragePath path;
  PathCost cost;
  PathVariant variant;

  /// Keeps the local walk when it is better at `effort` (or the first).
  void offer(const LocalArea& area, std::vector<int> local, const PathVariant& of, double turn_cost,
             double speed, const PathEffort& effort, std::vector<PathChoice>* weighed, int way) {
    cut_revisits(local, area.grid.size());
    const PathCost c = local_cost(local, turn_cost, speed);
    if (weighed != nullptr) weighed->push_back({c, of, way});
    if (path.cells.empty() || better_within(c, cost, effort.turns_within)) {
      path = to_global(area, local);
      cost = c;
      variant = of;
    }
  }

  /// The polish plan_area_path ends with, when its effort asks for one and
  /// the best does not already finish within turns_within.
  void polish(const Grid& grid, const std::vector<int>& cells, int start, double turn_cost, double speed,
              const PathEffort& effort, DistanceCache* tables) {
    constexpr double kEps = 1e-9;
    const bool fits = effort.turns_within > 0.0 && cost.time <= effort.turns_within + kEps;
    if (effort.polish_kicks == kNoPolish || path.cells.empty() || fits) return;
    const LocalArea area = crop(grid, cells, start, 0, 0);
    const int target = effort.turns_within > 0.0 ? static_cast<int>(effort.turns_within * speed + kEps) : 0;
    // A polished walk cannot be rebuilt from its variant: not weighed.
    offer(area,
          polish_walk(area, to_local(area, path),
                      PolishEffort{effort.polish_kicks, effort.polish_seed, target}, tables),
          variant, turn_cost, speed, effort, nullptr, 0);
  }
};

}  // namespace

AreaPath plan_area_path(const AreaPathQuery& query) {
  BestPath best;
  AreaPath out;
  std::vector<PathChoice>* weighed = query.keep_weighed ? &out.weighed : nullptr;
  // Weighed on local indices: only the winner is converted to grid cells.
  auto offer = [&](const LocalArea& area, std::vector<int> local, const PathVariant& variant, int way) {
    best.offer(area, std::move(local), variant, query.turn_cost, query.speed, query.effort, weighed, way);
  };
  for_each_candidate(query.grid, query.cells, query.start, query.effort, offer);
  best.polish(query.grid, query.cells, query.start, query.turn_cost, query.speed, query.effort, query.tables);
  out.path = std::move(best.path);
  out.chosen = best.variant;
  return out;
}

const PathChoice* best_choice(const std::vector<PathChoice>& weighed, double turns_within) {
  const PathChoice* pick = nullptr;
  for (const PathChoice& choice : weighed) {
    if (pick == nullptr || better_within(choice.cost, pick->cost, turns_within)) pick = &choice;
  }
  return pick;
}

AreaPath plan_area_path_from(const AreaPathQuery& query, const std::vector<PathChoice>& weighed) {
  const PathChoice* pick = best_choice(weighed, query.effort.turns_within);
  BestPath best;
  if (pick != nullptr)
    best = {rebuilt_area_path(query.grid, query.cells, query.start, *pick), pick->cost, pick->variant};
  best.polish(query.grid, query.cells, query.start, query.turn_cost, query.speed, query.effort, query.tables);
  return AreaPath{.path = std::move(best.path), .chosen = best.variant, .weighed = {}};
}

CoveragePath rebuilt_area_path(const Grid& grid, const std::vector<int>& cells, int start,
                               const PathChoice& choice) {
  CoveragePath out;
  PathEffort only;
  only.variant = choice.variant;
  for_each_candidate(grid, cells, start, only,
                     [&](const LocalArea& area, std::vector<int> local, const PathVariant&, int way) {
                       if (way != choice.way) return;
                       cut_revisits(local, area.grid.size());
                       out = to_global(area, local);
                     });
  return out;
}

CoveragePath repaired_area_path(const Grid& grid, const std::vector<int>& cells, int start,
                                const CoveragePath& before, const PolishEffort& effort,
                                DistanceCache* tables) {
  if (static_cast<int>(cells.size()) > kMaxPolishCells) return {};
  const LocalArea area = crop(grid, cells, start, 0, 0);
  std::vector<int> walk = repair_walk(area, to_local(area, before), effort, tables);
  if (walk.empty()) return {};
  cut_revisits(walk, area.grid.size());
  return to_global(area, walk);
}

}  // namespace gridsweep::refine_detail
