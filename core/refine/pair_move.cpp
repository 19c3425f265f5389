#include "core/refine/pair_move.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include "core/refine/move.hpp"

namespace gridsweep::refine_detail {

bool try_pair_move(SearchContext& ctx, SearchState& s, const SearchMode& mode, int a, int b) {
  if (s.cells_of(a).size() < 2) return false;
  for (int k = transfer_estimate(s, a, b); k >= 1; k /= 2) {
    if (ctx.budget.over(mode.cap)) return false;
    const bool blob = std::uniform_int_distribution<int>(0, 1)(ctx.rng) == 1;
    std::optional<Move> move = propose(ctx, s, mode, a, b, k, blob);
    if (!move) return false;
    ctx.budget.spend();
    const double before = std::max(s.time_of(a), s.time_of(b));
    if (!price(ctx, s, mode, *move, before + kEps)) continue;
    const double after = move->later_time();
    const bool evener = after <= before + kEps &&
                        move->donor_cost.time + move->receiver_cost.time < s.time_of(a) + s.time_of(b) - kEps;
    if (after < before - kEps || evener) {
      commit(ctx, s, std::move(*move));
      return true;
    }
  }
  return false;
}

}  // namespace gridsweep::refine_detail
