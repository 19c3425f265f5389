#include "core/refine/plan_memo.hpp"

#include <utility>

namespace gridsweep::refine_detail {

namespace {

bool same(const PathEffort& a, const PathEffort& b) {
  return a.variant.parity == b.variant.parity && a.variant.rows_first == b.variant.rows_first &&
         a.variant.kind == b.variant.kind && a.walks == b.walks && a.turns_within == b.turns_within &&
         a.polish_kicks == b.polish_kicks && a.polish_seed == b.polish_seed;
}

std::uint64_t hash(int robot, const std::vector<int>& cells, const PathEffort& effort) {
  // FNV-1a over the cells, then the few fields of the effort that vary.
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ULL;
  };
  for (int c : cells) mix(static_cast<std::uint64_t>(c));
  // Offsets keep the sentinels (kEither, kNoPolish: -1) apart from the 0s.
  mix(static_cast<std::uint64_t>(robot));
  mix(static_cast<std::uint64_t>(effort.variant.parity) + 2);
  mix(static_cast<std::uint64_t>(effort.variant.rows_first) + 2);
  mix(static_cast<std::uint64_t>(effort.variant.kind));
  mix(static_cast<std::uint64_t>(effort.polish_kicks) + 2);
  return h;
}

}  // namespace

const PlanMemo::Answer* PlanMemo::find(int robot, const std::vector<int>& cells,
                                       const PathEffort& effort) const {
  const auto it = answers_.find(hash(robot, cells, effort));
  if (it == answers_.end()) return nullptr;
  for (const Entry& entry : it->second) {
    if (entry.robot == robot && same(entry.effort, effort) && entry.cells == cells) return &entry.answer;
  }
  return nullptr;
}

void PlanMemo::store(int robot, const std::vector<int>& cells, const PathEffort& effort, Answer answer) {
  if (held_ + cells.size() > max_cells_) {
    answers_.clear();
    held_ = 0;
  }
  held_ += cells.size();
  answers_[hash(robot, cells, effort)].push_back(
      Entry{.robot = robot, .effort = effort, .cells = cells, .answer = std::move(answer)});
}

}  // namespace gridsweep::refine_detail
