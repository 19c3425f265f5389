#include "core/refine/area_planner.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "core/refine/parallel.hpp"

namespace gridsweep::refine_detail {

std::vector<PathAsk> asks_for_first(const std::vector<std::vector<int>>& cells, int count,
                                    const PathEffort& effort) {
  std::vector<PathAsk> asks;
  asks.reserve(static_cast<std::size_t>(count));
  for (int r = 0; r < count; ++r)
    asks.push_back(PathAsk{.robot = r, .cells = cells[static_cast<std::size_t>(r)], .effort = effort});
  return asks;
}

PathCost AreaPlanner::cost_for(int r, const CoveragePath& path) const {
  return cost_of(path, options_.turn_cost, problem_.robots()[static_cast<std::size_t>(r)].speed);
}

AreaPathQuery AreaPlanner::query(int r, const std::vector<int>& cells, const PathEffort& effort,
                                 bool keep_weighed, DistanceCache* tables) const {
  return AreaPathQuery{.grid = problem_.grid(),
                       .cells = cells,
                       .start = problem_.start_index(r),
                       .turn_cost = options_.turn_cost,
                       .speed = problem_.robots()[static_cast<std::size_t>(r)].speed,
                       .effort = effort,
                       .keep_weighed = keep_weighed,
                       .tables = tables};
}

PlanMemo::Answer AreaPlanner::plan_afresh(int r, const std::vector<int>& cells, const PathEffort& effort,
                                          DistanceCache* tables) const {
  const AreaPathQuery asked = query(r, cells, effort, false, tables);
  const std::vector<PathChoice>* candidates = weighed_for(r, cells, effort);
  AreaPath path = candidates != nullptr ? plan_area_path_from(asked, *candidates) : plan_area_path(asked);
  return PlanMemo::Answer{.path = std::move(path.path), .chosen = path.chosen};
}

bool AreaPlanner::parallel(const std::vector<PathAsk>& asks) const {
  if (options_.threads <= 1) return false;
  return std::all_of(asks.begin(), asks.end(),
                     [](const PathAsk& ask) { return ask.effort.polish_kicks == kNoPolish; });
}

PlanMemo::Answer AreaPlanner::planned(int r, const std::vector<int>& cells, const PathEffort& effort) {
  if (const PlanMemo::Answer* known = memo_.find(r, cells, effort)) return *known;
  PlanMemo::Answer answer = plan_afresh(r, cells, effort, &tables_);
  memo_.store(r, cells, effort, answer);
  return answer;
}

std::vector<PlanMemo::Answer> AreaPlanner::planned_all(const std::vector<PathAsk>& asks,
                                                       const Deadline& until) {
  std::vector<PlanMemo::Answer> out;
  if (!parallel(asks)) {
    for (const PathAsk& ask : asks) {
      if (until.passed()) break;
      out.push_back(planned(ask.robot, ask.cells, ask.effort));
    }
    return out;
  }
  // The memo's answers are looked up before any is stored, so the
  // pointers stay valid while the tasks copy them.
  std::vector<const PlanMemo::Answer*> known;
  known.reserve(asks.size());
  for (const PathAsk& ask : asks) known.push_back(memo_.find(ask.robot, ask.cells, ask.effort));
  out.resize(asks.size());
  const auto plan_one = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    const PathAsk& ask = asks[i];
    out[i] = known[i] != nullptr ? *known[i] : plan_afresh(ask.robot, ask.cells, ask.effort, nullptr);
  };
  const auto done = static_cast<std::size_t>(run_in_order(options_.threads, static_cast<int>(asks.size()),
                                                          plan_one, [&until] { return until.passed(); }));
  out.resize(done);
  // Stored in order, each only where planned() would have found none:
  // the memo's contents, and when it starts afresh, are those of the
  // asks planned one after the other.
  for (std::size_t i = 0; i < done; ++i) {
    const PathAsk& ask = asks[i];
    if (memo_.find(ask.robot, ask.cells, ask.effort) == nullptr)
      memo_.store(ask.robot, ask.cells, ask.effort, out[i]);
  }
  return out;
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

bool AreaPlanner::pair_in_parallel(const PathAsk& receiver, const PathAsk& donor) const {
  // Starting a thread costs tens of microseconds, about what a cycle merge
  // of a few hundred cells takes.
  constexpr std::size_t kCellsWorthAThread = 512;
  return options_.threads > 1 && std::min(receiver.cells.size(), donor.cells.size()) >= kCellsWorthAThread;
}

AreaPlanner::MovePaths AreaPlanner::for_move_pair(
    const PathAsk& receiver, const PathAsk& donor,
    const std::function<bool(const CoveragePath&)>& wants_donor) {
  const PlanMemo::Answer* known_receiver = memo_.find(receiver.robot, receiver.cells, receiver.effort);
  const PlanMemo::Answer* known_donor = memo_.find(donor.robot, donor.cells, donor.effort);
  if (known_receiver != nullptr || known_donor != nullptr || !pair_in_parallel(receiver, donor)) {
    MovePaths paths{.receiver = planned(receiver.robot, receiver.cells, receiver.effort).path, .donor = {}};
    if (wants_donor(paths.receiver)) paths.donor = planned(donor.robot, donor.cells, donor.effort).path;
    return paths;
  }
  // Neither is known: both are planned afresh, neither touching the
  // memo or the distance tables until both are done.
  std::array<PlanMemo::Answer, 2> answers;
  const std::array<const PathAsk*, 2> asks{&receiver, &donor};
  run_all(2, 2, [&](int k) {
    const PathAsk& ask = *asks[static_cast<std::size_t>(k)];
    answers[static_cast<std::size_t>(k)] = plan_afresh(ask.robot, ask.cells, ask.effort, nullptr);
  });
  memo_.store(receiver.robot, receiver.cells, receiver.effort, answers[0]);
  MovePaths paths{.receiver = std::move(answers[0].path), .donor = {}};
  if (!wants_donor(paths.receiver)) return paths;
  if (memo_.find(donor.robot, donor.cells, donor.effort) == nullptr)
    memo_.store(donor.robot, donor.cells, donor.effort, answers[1]);
  paths.donor = std::move(answers[1].path);
  return paths;
}

void AreaPlanner::start_weighing(int robots, bool walks) {
  weighed_.assign(static_cast<std::size_t>(robots), {});
  weighed_cells_.assign(static_cast<std::size_t>(robots), {});
  weighed_walks_ = walks;
}

AreaPath AreaPlanner::weigh(int r, const std::vector<int>& cells, const PathEffort& effort) {
  AreaPath path = plan_area_path(query(r, cells, effort, true, &tables_));
  const auto i = static_cast<std::size_t>(r);
  weighed_[i] = std::move(path.weighed);
  weighed_cells_[i] = cells;
  return path;
}

std::vector<PlanMemo::Answer> AreaPlanner::weigh_all(const std::vector<PathAsk>& asks,
                                                     const Deadline& until) {
  std::vector<PlanMemo::Answer> out;
  if (!parallel(asks)) {
    for (const PathAsk& ask : asks) {
      if (until.passed()) break;
      AreaPath path = weigh(ask.robot, ask.cells, ask.effort);
      out.push_back(PlanMemo::Answer{.path = std::move(path.path), .chosen = path.chosen});
    }
    return out;
  }
  // No ask is polished, so none needs the distance tables.
  std::vector<AreaPath> paths(asks.size());
  const auto weigh_one = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    const PathAsk& ask = asks[i];
    paths[i] = plan_area_path(query(ask.robot, ask.cells, ask.effort, true, nullptr));
  };
  const auto done = static_cast<std::size_t>(run_in_order(options_.threads, static_cast<int>(asks.size()),
                                                          weigh_one, [&until] { return until.passed(); }));
  for (std::size_t i = 0; i < done; ++i) {
    const auto r = static_cast<std::size_t>(asks[i].robot);
    weighed_[r] = std::move(paths[i].weighed);
    weighed_cells_[r] = asks[i].cells;
    out.push_back(PlanMemo::Answer{.path = std::move(paths[i].path), .chosen = paths[i].chosen});
  }
  return out;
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
