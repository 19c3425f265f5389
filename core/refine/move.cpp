#include "core/refine/move.hpp"

#include <algorithm>
#include <utility>

namespace gridsweep::refine_detail {

double Move::later_time() const { return std::max(donor_cost.time, receiver_cost.time); }

std::optional<Move> propose(SearchContext& ctx, const SearchState& s, const SearchMode& mode, int a, int b,
                            int k, bool blob) {
  PickedCells picked = ctx.picker.pick(s, a, b, k, blob, mode.parity, ctx.rng);
  if (picked.cells.empty()) return std::nullopt;
  CellsAfter after = ctx.picker.cells_after(s, a, b, picked);
  return Move{.donor = a,
              .receiver = b,
              .moved = std::move(picked.cells),
              .donor_cells = std::move(after.donor),
              .receiver_cells = std::move(after.receiver),
              .donor_path = {},
              .receiver_path = {},
              .donor_cost = {},
              .receiver_cost = {}};
}

double at_least_time(const SearchContext& ctx, int r, const std::vector<int>& cells) {
  return static_cast<double>(cells.size()) / ctx.speed(r);
}

namespace {

/// price() when neither path is polished: the two may be planned at once.
bool price_unpolished(SearchContext& ctx, const SearchState& s, Move& move, double limit) {
  const auto a = static_cast<std::size_t>(move.donor);
  const auto b = static_cast<std::size_t>(move.receiver);
  const PathAsk receiver{.robot = move.receiver,
                         .cells = move.receiver_cells,
                         .effort = PathEffort{.variant = s.variant[b], .walks = false}};
  const PathAsk donor{.robot = move.donor,
                      .cells = move.donor_cells,
                      .effort = PathEffort{.variant = s.variant[a], .walks = false}};
  AreaPlanner::MovePaths paths = ctx.planner.for_move_pair(receiver, donor, [&](const CoveragePath& path) {
    return ctx.planner.cost_for(move.receiver, path).time <= limit;
  });
  move.receiver_path = std::move(paths.receiver);
  move.receiver_cost = ctx.planner.cost_for(move.receiver, move.receiver_path);
  if (!paths.donor) return false;
  move.donor_path = std::move(*paths.donor);
  move.donor_cost = ctx.planner.cost_for(move.donor, move.donor_path);
  return true;
}

}  // namespace

bool price(SearchContext& ctx, const SearchState& s, const SearchMode& mode, Move& move, double limit) {
  const auto a = static_cast<std::size_t>(move.donor);
  const auto b = static_cast<std::size_t>(move.receiver);
  if (at_least_time(ctx, move.receiver, move.receiver_cells) > limit) return false;
  if (mode.polish_kicks == kNoPolish) return price_unpolished(ctx, s, move, limit);
  move.receiver_path =
      ctx.planner.for_move(move.receiver, move.receiver_cells, s.variant[b], s.paths[b], mode.polish_kicks);
  move.receiver_cost = ctx.planner.cost_for(move.receiver, move.receiver_path);
  if (move.receiver_cost.time > limit) return false;
  move.donor_path =
      ctx.planner.for_move(move.donor, move.donor_cells, s.variant[a], s.paths[a], mode.polish_kicks);
  move.donor_cost = ctx.planner.cost_for(move.donor, move.donor_path);
  return true;
}

int transfer_estimate(const SearchState& s, int a, int b) {
  const double per_a = s.time_of(a) / static_cast<double>(s.cells_of(a).size());
  const double per_b = s.time_of(b) / static_cast<double>(s.cells_of(b).size());
  const double k = (s.time_of(a) - s.time_of(b)) / (per_a + per_b);
  return std::clamp(static_cast<int>(k), 1, static_cast<int>(s.cells_of(a).size()) - 1);
}

void commit(SearchContext& ctx, SearchState& s, Move move) {
  ++ctx.counts.accepted;
  ++ctx.counts.committed;
  for (int c : move.moved) s.owner[static_cast<std::size_t>(c)] = move.receiver;
  const auto a = static_cast<std::size_t>(move.donor);
  const auto b = static_cast<std::size_t>(move.receiver);
  s.cells[a] = std::move(move.donor_cells);
  s.cells[b] = std::move(move.receiver_cells);
  s.paths[a] = std::move(move.donor_path);
  s.paths[b] = std::move(move.receiver_path);
  s.cost[a] = move.donor_cost;
  s.cost[b] = move.receiver_cost;
}

}  // namespace gridsweep::refine_detail
