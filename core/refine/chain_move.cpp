#include "core/refine/chain_move.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "core/refine/move.hpp"

namespace gridsweep::refine_detail {

namespace {

/// A chain's far end must finish sooner than its near end by at least this
/// many cells' worth (blocks of four when the search keeps blocks whole).
constexpr double kChainGapCells = 1.0;
constexpr double kCellsPerBlock = 4.0;
/// Seeds a link tries before the chain gives up on it.
constexpr int kChainSeedTries = 4;
/// Parents in the breadth-first search for a chain.
constexpr int kUnvisited = -2;
constexpr int kChainRoot = -1;

/// The fewest-hops chain from a, through robots that finish sooner than
/// a, to one that finishes sooner by more than a block's worth of a's
/// time; only a-b-c or longer, since direct neighbours were tried.
std::vector<int> chain_to_sooner(const SearchContext& ctx, const SearchState& s, const SearchMode& mode,
                                 int a) {
  const double per_cell = s.time_of(a) / static_cast<double>(s.cells_of(a).size());
  const double gap =
      per_cell * (mode.parity != kSingleCells ? kChainGapCells * kCellsPerBlock : kChainGapCells);
  std::vector<int> parent(static_cast<std::size_t>(ctx.robots()), kUnvisited);
  parent[static_cast<std::size_t>(a)] = kChainRoot;
  std::vector<int> queue{a};
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int r = queue[h];
    for (int q : neighbours(ctx.grid(), s, r)) {
      if (parent[static_cast<std::size_t>(q)] != kUnvisited || s.time_of(q) >= s.time_of(a) - kEps) continue;
      parent[static_cast<std::size_t>(q)] = r;
      if (r != a && s.time_of(q) < s.time_of(a) - gap) {
        std::vector<int> chain;
        for (int v = q; v != kChainRoot; v = parent[static_cast<std::size_t>(v)]) chain.push_back(v);
        std::reverse(chain.begin(), chain.end());
        return chain;
      }
      queue.push_back(q);
    }
  }
  return {};
}

/// The chain move's proposal: s with about k cells handed over along every
/// link of the chain, the donor end first (price_chain plans the paths);
/// none when a link has no cell to give.
std::optional<SearchState> propose_chain(SearchContext& ctx, const SearchState& s, const SearchMode& mode,
                                         const std::vector<int>& chain, int k, bool blob) {
  SearchState next = s;
  for (std::size_t h = 0; h + 1 < chain.size(); ++h) {
    const int from = chain[h];
    const int to = chain[h + 1];
    PickedCells picked;
    // A link that would cut a large part of its sub-area off (and so pass
    // it on whole) is tried again from another seed: the chain is meant
    // to shift a few cells, not to empty a robot in the middle.
    for (int attempt = 0; attempt < kChainSeedTries; ++attempt) {
      picked = ctx.picker.pick(next, from, to, k, blob || attempt > 0, mode.parity, ctx.rng);
      if (picked.cells.size() <= 2 * static_cast<std::size_t>(k) + 4) break;
      picked.cells.clear();
    }
    if (picked.cells.empty()) return std::nullopt;
    CellsAfter after = ctx.picker.cells_after(next, from, to, picked);
    next.cells[static_cast<std::size_t>(from)] = std::move(after.donor);
    next.cells[static_cast<std::size_t>(to)] = std::move(after.receiver);
    for (int c : picked.cells) next.owner[static_cast<std::size_t>(c)] = to;
  }
  return next;
}

/// The chain move's price: plans the paths of the chain's robots in
/// `next`, the receiving end first (it gains cells, so it fails most):
/// true when every one finishes before `limit`, false at the first that
/// does not.
bool price_chain(SearchContext& ctx, const SearchState& s, const SearchMode& mode, SearchState& next,
                 const std::vector<int>& chain, double limit) {
  for (const int r : chain) {
    if (at_least_time(ctx, r, next.cells_of(r)) >= limit) return false;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const auto i = static_cast<std::size_t>(*it);
    next.paths[i] = ctx.planner.for_move(*it, next.cells[i], next.variant[i], s.paths[i], mode.polish_kicks);
    next.cost[i] = ctx.planner.cost_for(*it, next.paths[i]);
    if (next.cost[i].time >= limit) return false;
  }
  return true;
}

void commit_chain(SearchContext& ctx, SearchState& s, SearchState next) {
  ++ctx.counts.accepted;
  ++ctx.counts.committed;
  s = std::move(next);
}

}  // namespace

bool try_chain_move(SearchContext& ctx, SearchState& s, const SearchMode& mode, int a) {
  FailedChain& failed = ctx.failed_chain;
  if (failed.at_commit == ctx.counts.committed && failed.robot == a) return false;
  failed = FailedChain{.at_commit = ctx.counts.committed, .robot = a};
  const std::vector<int> chain = chain_to_sooner(ctx, s, mode, a);
  if (chain.size() < 3) return false;
  for (int k = transfer_estimate(s, a, chain.back()); k >= 1; k /= 2) {
    if (ctx.budget.over(mode.cap)) return false;
    const bool blob = std::uniform_int_distribution<int>(0, 1)(ctx.rng) == 1;
    std::optional<SearchState> next = propose_chain(ctx, s, mode, chain, k, blob);
    if (!next) return false;
    // An iteration re-plans two sub-areas; a chain re-plans one a robot.
    ctx.budget.spend(static_cast<int>(chain.size() / 2));
    if (price_chain(ctx, s, mode, *next, chain, s.time_of(a) - kEps)) {
      commit_chain(ctx, s, std::move(*next));
      return true;
    }
  }
  return false;
}

}  // namespace gridsweep::refine_detail
