#include "core/refine/kick.hpp"

#include <optional>
#include <utility>
#include <vector>

#include "core/refine/move.hpp"

namespace gridsweep::refine_detail {

namespace {

/// A kick hands over between 1 and this many cells: enough to reshape a
/// boundary, too few to upset the balance.
constexpr int kMostKickCells = 6;

}  // namespace

void try_kick(SearchContext& ctx, SearchState& s, const SearchMode& mode) {
  const int a = std::uniform_int_distribution<int>(0, ctx.robots() - 1)(ctx.rng);
  const std::vector<int> near = neighbours(ctx.grid(), s, a);
  if (near.empty() || s.cells_of(a).size() < 2) return;
  const int b = near[static_cast<std::size_t>(
      std::uniform_int_distribution<int>(0, static_cast<int>(near.size()) - 1)(ctx.rng))];
  const int k = std::uniform_int_distribution<int>(1, kMostKickCells)(ctx.rng);
  std::optional<Move> move = propose(ctx, s, mode, a, b, k, true);
  if (!move) return;
  ctx.budget.spend();
  if (!price(ctx, s, mode, *move, s.objective() - kEps)) return;
  if (move->later_time() < s.objective() - kEps) commit(ctx, s, std::move(*move));
}

}  // namespace gridsweep::refine_detail
