#include "core/refine/area_planner.hpp"

#include <utility>

namespace gridsweep::refine_detail {

PathCost AreaPlanner::cost_for(int r, const CoveragePath& path) const {
  return cost_of(path, options_.turn_cost, problem_.robots()[static_cast<std::size_t>(r)].speed);
}

AreaPathQuery AreaPlanner::query(int r, const std::vector<int>& cells, const PathEffort& effort,
                                 bool keep_weighed) {
  return AreaPathQuery{.grid = problem_.grid(),
                       .cells = cells,
                       .start = problem_.start_index(r),
                       .turn_cost = options_.turn_cost,
                       .speed = problem_.robots()[static_cast<std::size_t>(r)].speed,
                       .effort = effort,
                       .keep_weighed = keep_weighed,
                       .tables = &tables_};
}

PlanMemo::Answer AreaPlanner::planned(int r, const std::vector<int>& cells, const PathEffort& effort) {
  if (const PlanMemo::Answer* known = memo_.find(r, cells, effort)) return *known;
  const std::vector<PathChoice>* candidates = weighed_for(r, cells, effort);
  AreaPath path = candidates != nullptr ? plan_area_path_from(query(r, cells, effort, false), *candidates)
                                        : plan_area_path(query(r, cells, effort, false));
  PlanMemo::Answer answer{.path = std::move(path.path), .chosen = path.chosen};
  memo_.store(r, cells, effort, answer);
  return answer;
}

CoveragePath AreaPlanner::for_move(int r, const std::vector<int>& cells, const PathVariant& variant,
                                   const CoveragePath& before, int polish_kicks) {
  if (polish_kicks != kNoPolish) {
    CoveragePath repaired = repaired_area_path(
        problem_.grid(), cells, problem_.start_index(r), before,
        PolishEffort{.kicks = polish_kicks, .seed = polish_seed(r), .target_length = 0}, &tables_);
    if (!repaired.cells.empty()) return repaired;
  }
  return planned(r, cells, PathEffort{.variant = variant, .walks = false}).path;
}

void AreaPlanner::start_weighing(int robots, bool walks) {
  weighed_.assign(static_cast<std::size_t>(robots), {});
  weighed_cells_.assign(static_cast<std::size_t>(robots), {});
  weighed_walks_ = walks;
}

AreaPath AreaPlanner::weigh(int r, const std::vector<int>& cells, const PathEffort& effort) {
  AreaPath path = plan_area_path(query(r, cells, effort, true));
  const auto i = static_cast<std::size_t>(r);
  weighed_[i] = std::move(path.weighed);
  weighed_cells_[i] = cells;
  return path;
}

const std::vector<PathChoice>* AreaPlanner::weighed_for(int r, const std::vector<int>& cells,
                                                        const PathEffort& effort) const {
  const auto i = static_cast<std::size_t>(r);
  const PathVariant& v = effort.variant;
  const bool every_variant = v.parity == PathVariant::kEither && v.rows_first == PathVariant::kEither &&
                             v.kind == PathVariant::Kind::kAny;
  if (!every_variant || effort.walks != weighed_walks_ || i >= weighed_.size() || weighed_[i].empty())
    return nullptr;
  return weighed_cells_[i] == cells ? &weighed_[i] : nullptr;
}

CoveragePath AreaPlanner::rebuilt(int r, const std::vector<int>& cells, const PathChoice& choice) const {
  return rebuilt_area_path(problem_.grid(), cells, problem_.start_index(r), choice);
}

}  // namespace gridsweep::refine_detail
