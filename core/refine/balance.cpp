#include "core/refine/balance.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/refine/chain_move.hpp"
#include "core/refine/kick.hpp"
#include "core/refine/pair_move.hpp"

namespace gridsweep::refine_detail {

namespace {

/// Kicks a search tries after the balancing converges, per robot.
constexpr int kKicksPerRobot = 2;

/// Robots, the latest first.
std::vector<int> latest_first(const SearchState& s) {
  std::vector<int> order(s.cells.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return s.time_of(a) > s.time_of(b); });
  return order;
}

}  // namespace

void balance(SearchContext& ctx, SearchState& s, const SearchMode& mode) {
  for (;;) {
    bool moved = false;
    for (int a : latest_first(s)) {
      for (int b : neighbours(ctx.grid(), s, a)) {
        if (s.time_of(b) >= s.time_of(a) - kEps) break;
        if (try_pair_move(ctx, s, mode, a, b)) {
          moved = true;
          break;
        }
        if (ctx.budget.over(mode.cap)) return;
      }
      if (ctx.budget.over(mode.cap)) return;
      // Chains only for the latest robot, and only in a round that has
      // moved nothing yet: for the others they cost more re-planning than
      // the balance they buy.
      if (!moved && s.time_of(a) >= s.objective() - kEps && try_chain_move(ctx, s, mode, a)) moved = true;
      if (ctx.budget.over(mode.cap)) return;
    }
    if (!moved) return;
  }
}

void search(SearchContext& ctx, SearchState& s, const SearchMode& mode) {
  balance(ctx, s, mode);
  for (int kick = 0; kick < kKicksPerRobot * ctx.robots() && !ctx.budget.over(mode.cap); ++kick) {
    try_kick(ctx, s, mode);
    balance(ctx, s, mode);
  }
}

}  // namespace gridsweep::refine_detail
