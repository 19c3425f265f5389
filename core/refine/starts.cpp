#include "core/refine/starts.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <utility>

#include "core/partition/balanced_voronoi.hpp"
#include "core/partition/even_out.hpp"

namespace gridsweep::refine_detail {

namespace {

/// Rounds of sharing the cells out at each robot's rate of covering them.
constexpr int kTimeEvenRounds = 8;

/// The robot whose start lies in each cell, kNoRobot elsewhere.
std::vector<int> start_owners(const Problem& problem) {
  std::vector<int> out(static_cast<std::size_t>(problem.grid().size()), kNoRobot);
  for (int r = 0; r < problem.robot_count(); ++r) out[static_cast<std::size_t>(problem.start_index(r))] = r;
  return out;
}

/// The robot a block goes to wholly: the one whose start it holds, else
/// the one holding most of it; none when it holds two starts and stays
/// split.
std::optional<int> block_winner(const SearchState& s, const Block& block,
                                const std::vector<int>& start_owner) {
  int winner = kNoRobot;
  int starts = 0;
  std::array<int, 4> votes{};
  for (int k = 0; k < block.count; ++k) {
    const int cell = block.cells[static_cast<std::size_t>(k)];
    if (start_owner[static_cast<std::size_t>(cell)] != kNoRobot) {
      winner = start_owner[static_cast<std::size_t>(cell)];
      ++starts;
    }
    for (int m = 0; m < block.count; ++m) {
      if (s.owner[static_cast<std::size_t>(block.cells[static_cast<std::size_t>(m)])] ==
          s.owner[static_cast<std::size_t>(cell)])
        ++votes[static_cast<std::size_t>(k)];
    }
  }
  if (starts > 1) return std::nullopt;
  if (winner != kNoRobot) return winner;
  const auto k =
      static_cast<std::size_t>(std::max_element(votes.begin(), votes.begin() + block.count) - votes.begin());
  return s.owner[static_cast<std::size_t>(block.cells[k])];
}

/// Cells not connected to their owner's start go to the owner of the
/// connected cell a breadth-first search from all connected cells
/// reaches them from, which keeps every sub-area connected.
void reconnect(const Problem& problem, SearchState& s) {
  const Grid& grid = problem.grid();
  std::vector<char> reached(static_cast<std::size_t>(grid.size()), 0);
  std::vector<int> queue;
  std::array<int, 4> next{};
  for (int r = 0; r < problem.robot_count(); ++r) {
    const int start = problem.start_index(r);
    std::size_t head = queue.size();
    queue.push_back(start);
    reached[static_cast<std::size_t>(start)] = 1;
    for (; head < queue.size(); ++head) {
      const int n = grid.free_neighbours(queue[head], next);
      for (int k = 0; k < n; ++k) {
        const int j = next[static_cast<std::size_t>(k)];
        if (reached[static_cast<std::size_t>(j)] == 0 && s.owner[static_cast<std::size_t>(j)] == r) {
          reached[static_cast<std::size_t>(j)] = 1;
          queue.push_back(j);
        }
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int n = grid.free_neighbours(i, next);
    for (int k = 0; k < n; ++k) {
      const int j = next[static_cast<std::size_t>(k)];
      if (reached[static_cast<std::size_t>(j)] == 0) {
        reached[static_cast<std::size_t>(j)] = 1;
        s.owner[static_cast<std::size_t>(j)] = s.owner[static_cast<std::size_t>(i)];
        queue.push_back(j);
      }
    }
  }
}

}  // namespace

SearchState state_of(SearchContext& ctx, const Plan& plan) {
  SearchState s;
  s.owner = plan.partition.owner;
  s.cells.resize(static_cast<std::size_t>(ctx.robots()));
  if (plan.paths.empty()) {
    s.paths.resize(static_cast<std::size_t>(ctx.robots()));
    s.cost.resize(static_cast<std::size_t>(ctx.robots()));
    s.variant.resize(static_cast<std::size_t>(ctx.robots()));
    plan_owned(ctx, s, kSingleCells, Spend::kNothing);
    return s;
  }
  s.paths = plan.paths;
  list_cells(s, ctx.grid().size());
  for (int r = 0; r < ctx.robots(); ++r)
    s.cost.push_back(ctx.planner.cost_for(r, s.paths[static_cast<std::size_t>(r)]));
  // The partition's paths come from the path stage; the search plans them
  // by cycle merging from the first alignment, rows first, until a
  // re-plan finds the way that wins for each robot.
  s.variant.assign(static_cast<std::size_t>(ctx.robots()),
                   PathVariant{.parity = 0, .rows_first = 1, .kind = PathVariant::Kind::kCycles});
  return s;
}

void square_up(SearchContext& ctx, SearchState& s, int parity) {
  const Grid& grid = ctx.grid();
  const std::vector<int> start_owner = start_owners(ctx.problem);
  for (int r = -(parity / 2); r < grid.rows(); r += 2) {
    for (int c = -(parity % 2); c < grid.cols(); c += 2) {
      Block block;
      for (const Cell x : {Cell{r, c}, Cell{r, c + 1}, Cell{r + 1, c}, Cell{r + 1, c + 1}}) {
        if (grid.is_free(x)) block.cells[static_cast<std::size_t>(block.count++)] = grid.index(x);
      }
      if (block.count == 0) continue;
      const std::optional<int> winner = block_winner(s, block, start_owner);
      if (!winner) continue;
      for (int k = 0; k < block.count; ++k)
        s.owner[static_cast<std::size_t>(block.cells[static_cast<std::size_t>(k)])] = *winner;
    }
  }
  reconnect(ctx.problem, s);
  plan_owned(ctx, s, parity);
}

void plan_owned(SearchContext& ctx, SearchState& s, int parity, Spend spend) {
  list_cells(s, ctx.grid().size());
  const PathEffort effort{
      .variant = {.parity = parity, .rows_first = PathVariant::kEither, .kind = PathVariant::Kind::kAny},
      .walks = true};
  // Every path is planned: the callers checked that the budget affords
  // them all, or need the paths whatever the budget (Spend::kNothing).
  // Once the deadline has passed, the rest get the quickest path there is,
  // one cycle merge: a valid plan by the deadline beats a better one after.
  std::vector<PlanMemo::Answer> planned =
      ctx.planner.planned_all(asks_for_first(s.cells, ctx.robots(), effort), ctx.budget.deadline());
  const PathEffort quickest{.variant = {.parity = parity == kSingleCells ? 0 : parity,
                                        .rows_first = 1,
                                        .kind = PathVariant::Kind::kCycles},
                            .walks = false};
  for (auto r = static_cast<int>(planned.size()); r < ctx.robots(); ++r)
    planned.push_back(ctx.planner.planned(r, s.cells[static_cast<std::size_t>(r)], quickest));
  for (int r = 0; r < ctx.robots(); ++r) {
    const auto i = static_cast<std::size_t>(r);
    if (spend == Spend::kIterations) ctx.budget.spend();
    s.paths[i] = std::move(planned[i].path);
    s.variant[i] = planned[i].chosen;
    s.cost[i] = ctx.planner.cost_for(r, s.paths[i]);
  }
}

void even_by_time(SearchContext& ctx, SearchState& s) {
  for (int round = 0; round < kTimeEvenRounds && ctx.budget.affords(ctx.robots()); ++round) {
    std::vector<double> rates;
    for (int r = 0; r < ctx.robots(); ++r) {
      const auto i = static_cast<std::size_t>(r);
      rates.push_back(static_cast<double>(s.cells[i].size()) / std::max(1.0, s.cost[i].time));
    }
    Partition partition{s.owner};
    even_out(ctx.problem, partition, fair_shares(ctx.problem, partition, rates), ctx.budget.deadline());
    if (ctx.budget.time_up()) return;
    SearchState evened = s;
    evened.owner = std::move(partition.owner);
    plan_owned(ctx, evened, kSingleCells);
    if (!evened.beats(s)) return;
    // Another round only after one that lowered the objective: rounds at
    // the same makespan would only spend the search's iterations.
    const bool sooner = evened.objective() < s.objective() - kEps;
    s = std::move(evened);
    if (!sooner) return;
  }
}

bool compact_owners(SearchContext& ctx, std::vector<int>& owner) {
  try {
    owner = partition_balanced_voronoi(ctx.problem, ctx.budget.deadline()).owner;
    return true;
  } catch (const DeadlineExceeded&) {
    ctx.budget.note_time_stop();
    return false;
  }
}

}  // namespace gridsweep::refine_detail
