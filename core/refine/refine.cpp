#include "core/refine/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <optional>
#include <random>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "core/partition/balanced_voronoi.hpp"
#include "core/refine/area_path.hpp"
#include "core/refine/straighten.hpp"

namespace gridsweep {

namespace {

using refine_detail::AreaPath;
using refine_detail::AreaPathQuery;
using refine_detail::better_within;
using refine_detail::cost_of;
using refine_detail::PathChoice;
using refine_detail::PathCost;
using refine_detail::PathEffort;
using refine_detail::PathVariant;
using refine_detail::plan_area_path;
using refine_detail::PolishEffort;

constexpr double kEps = 1e-9;
/// The budget when options.refine_iterations is 0: iterations per robot,
/// capped by cells re-planned in all (an iteration re-plans two sub-areas),
/// so that 40x40 maps converge and a 512x512 map with 64 robots stays
/// within a few seconds. It depends on the problem only, never on time.
constexpr int kAutoIterationsPerRobot = 150;
constexpr double kAutoCellsReplanned = 4.0e6;
/// Perturbations tried after the balancing converges, per robot.
constexpr int kKicksPerRobot = 2;
/// Search iterations per robot below which only the compact start is searched.
constexpr int kRoomyIterationsPerRobot = 120;
/// Search iterations per free cell from which the plan as given is searched too.
constexpr int kAmpleIterationsPerCell = 2;
/// Iterations per robot of single-cell moves after a search on whole blocks.
constexpr int kCellRoundIterationsPerRobot = 10;
/// A chain's far end must finish sooner than its near end by at least this
/// many cells' worth (blocks of four when the search keeps blocks whole).
constexpr double kChainGapCells = 1.0;
constexpr int kChainSeedTries = 4;
/// Kicks of the iterated local search that shortens each final path, and
/// of each path a move of the balancing round on polished paths repairs.
/// With the polish's wider kicks (walk_polish.cpp), 120 and 15 find plans
/// as short as 200 and 30 did with narrower ones (geometric mean llp/LB
/// over 22 maps x 3 seeds 1.1105 against 1.1106) for 12 % fewer
/// instructions on paper-b.
constexpr int kPolishKicks = 120;
/// The balancing round on polished paths: moves per robot.
constexpr int kRebalanceMovesPerRobot = 6;
constexpr int kRebalanceKicks = 15;
/// Rewirings straighten may weigh per cell of a path: a bound for paths
/// of thousands of cells, which need about 30 (blocks-512-64); a 40x40
/// map's need fewer than 20.
constexpr std::int64_t kStraightenWorkPerCell = 64;
/// Caps those moves by the squared cells they polish in all: four robots on
/// 40x40 get their 24 moves, 32 on den520d (880 cells each) four.
constexpr double kRebalanceWork = 3.2e6;
/// Iterations per robot kept back from the searches for the passes after
/// them: re-planning, polish, the balancing round on polished paths, turns.
constexpr int kFinishIterationsPerRobot = kRebalanceMovesPerRobot + 4;

int auto_budget(const Problem& problem) {
  const int n = problem.robot_count();
  const double mean_area = std::max(1.0, static_cast<double>(problem.grid().free_count()) / n);
  const int by_cells = static_cast<int>(kAutoCellsReplanned / (2.0 * mean_area));
  return std::min(kAutoIterationsPerRobot * n + 100, std::max(200, by_cells));
}

Deadline refine_deadline(const PlanOptions& options, const Deadline& outer) {
  if (options.time_limit_ms <= 0) return outer;
  const auto own = Deadline::Clock::now() + std::chrono::milliseconds(options.time_limit_ms);
  return Deadline(std::min(own, outer.at()));
}

/// A candidate move: the new cells and paths of a donor and a receiver.
struct Move {
  int donor = -1;
  int receiver = -1;
  std::vector<int> moved;  ///< cells that change owner, donor -> receiver
  std::vector<int> donor_cells;
  std::vector<int> receiver_cells;
  CoveragePath donor_path;
  CoveragePath receiver_path;
  PathCost donor_cost;
  PathCost receiver_cost;
};

/// A whole candidate plan: owners, each robot's cells (ascending), paths and costs.
struct State {
  std::vector<int> owner;
  std::vector<std::vector<int>> cells;
  std::vector<CoveragePath> paths;
  std::vector<PathCost> cost;
  std::vector<PathVariant> variant;  ///< per robot, the way its path is planned during the search

  double objective() const {
    double worst = 0.0;
    for (const PathCost& c : cost) worst = std::max(worst, c.time);
    return worst;
  }
  double total() const {
    double sum = 0.0;
    for (const PathCost& c : cost) sum += c.time;
    return sum;
  }
  /// Finishes sooner, then less work in all.
  bool beats(const State& other) const {
    if (objective() < other.objective() - kEps) return true;
    if (objective() > other.objective() + kEps) return false;
    return total() < other.total() - kEps;
  }
};

/// A search's starting point: its plan, and the block alignment its moves
/// keep whole (-1 for single cells).
struct Start {
  State state;
  int parity = -1;
};

/// plan_area_path's answers by their inputs, for one refine call. A plan is
/// a function of the robot, its cells and the effort alone, and the search
/// proposes many a hand-over again after other moves changed nothing
/// around it (28 % of the calls on paper-a-1 and 44 % on paper-b-1 repeated
/// an earlier one). Holds at most kMaxCells cells of sub-areas in all, and
/// starts afresh when full, which keeps it cheap and changes no answer.
class PlanMemo {
 public:
  struct Answer {
    CoveragePath path;
    PathVariant chosen;
  };

  const Answer* find(int robot, const std::vector<int>& cells, const PathEffort& effort) const {
    const auto it = answers_.find(hash(robot, cells, effort));
    if (it == answers_.end()) return nullptr;
    for (const Entry& entry : it->second) {
      if (entry.robot == robot && same(entry.effort, effort) && entry.cells == cells) return &entry.answer;
    }
    return nullptr;
  }

  void store(int robot, const std::vector<int>& cells, const PathEffort& effort, Answer answer) {
    if (held_ + cells.size() > kMaxCells) {
      answers_.clear();
      held_ = 0;
    }
    held_ += cells.size();
    answers_[hash(robot, cells, effort)].push_back({robot, effort, cells, std::move(answer)});
  }

 private:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 20;

  struct Entry {
    int robot;
    PathEffort effort;
    std::vector<int> cells;
    Answer answer;
  };

  static bool same(const PathEffort& a, const PathEffort& b) {
    return a.variant.parity == b.variant.parity && a.variant.rows_first == b.variant.rows_first &&
           a.variant.kind == b.variant.kind && a.walks == b.walks && a.turns_within == b.turns_within &&
           a.polish_kicks == b.polish_kicks && a.polish_seed == b.polish_seed;
  }

  static std::uint64_t hash(int robot, const std::vector<int>& cells, const PathEffort& effort) {
    // FNV-1a over the cells, then the few fields of the effort that vary.
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&h](std::uint64_t v) {
      h ^= v;
      h *= 1099511628211ULL;
    };
    for (int c : cells) mix(static_cast<std::uint64_t>(c));
    // Offsets keep the -1s ("either") apart from the 0s.
    mix(static_cast<std::uint64_t>(robot));
    mix(static_cast<std::uint64_t>(effort.variant.parity) + 2);
    mix(static_cast<std::uint64_t>(effort.variant.rows_first) + 2);
    mix(static_cast<std::uint64_t>(effort.variant.kind));
    mix(static_cast<std::uint64_t>(effort.polish_kicks) + 2);
    return h;
  }

  std::unordered_map<std::uint64_t, std::vector<Entry>> answers_;
  std::size_t held_ = 0;
};

class Refiner {
 public:
  Refiner(const Problem& problem, const PlanOptions& options, const Deadline& deadline)
      : problem_(problem),
        grid_(problem.grid()),
        options_(options),
        deadline_(deadline),
        rng_(options.seed),
        stamp_(static_cast<std::size_t>(grid_.size()), 0) {
    budget_ = options.refine_iterations > 0 ? options.refine_iterations : auto_budget(problem);
  }

  Plan run(const Plan& original) {
    const State initial = from_plan(original);
    stats_.start_objective = initial.objective();
    if (out_of_budget()) {
      stats_.end_objective = stats_.start_objective;
      return original;
    }
    // Two starts are searched: the partition squared up to whole 2x2
    // blocks of the alignment the obstacles leave most blocks whole in,
    // where cycle merging is exact, and compact sub-areas of the right
    // sizes (a weighted Voronoi split) squared up the same way, since
    // RPEP's regions, grown cell by cell, can be ragged enough that no
    // local move straightens them. Each gets a sixth of the budget, then
    // the better (or the plan as given, should both be worse) the rest.
    // Searching the plan as given as a third start won 5 of 66 runs (22
    // maps, 3 seeds) and made the mean no better. The polish and the
    // passes after it keep a share of their own (at most a quarter), so a
    // search that uses all it may use is still followed by them.
    const int searches = budget_ - std::min(kFinishIterationsPerRobot * robots(), budget_ / 4);
    const int parity = best_block_parity();
    std::array<Start, 3> starts{Start{initial, -1}, Start{initial, parity}, Start{initial, parity}};
    // On a budget too small for two descents to get far (large maps), the
    // compact start alone: the squared one starts faster but ends worse
    // (den520d-k32 with 6000 iterations each: 984 against 963).
    const bool roomy = searches >= kRoomyIterationsPerRobot * robots();
    // On small maps the budget is ample and the plan as given is searched
    // too: whole blocks fit a few dozen cells badly (docs' 6x9 mixed-fleet
    // example finishes at 14 from it, at 16 from the other two).
    if (searches >= kAmpleIterationsPerCell * grid_.free_count()) {
      improve_paths(starts[0].state, PathEffort{{-1, -1, PathVariant::Kind::kAny}, true});
      search(starts[0].state, -1, stats_.iterations + searches / 6);
    }
    // Squaring up re-plans every path, an iteration each.
    if (roomy && affords(robots())) {
      square_up(starts[1].state, parity);
      search(starts[1].state, parity, stats_.iterations + searches / 6);
    }
    if (affords(robots()) && compact_owners(starts[2].state.owner)) {
      square_up(starts[2].state, parity);
      search(starts[2].state, parity, roomy ? stats_.iterations + searches / 6 : searches);
    }
    Start* best_start = &starts[0];
    for (Start& start : starts) {
      if (start.state.beats(best_start->state)) best_start = &start;
    }
    // Whole blocks cannot split an odd share of blocks evenly (8 robots
    // on 340 blocks: 43 or 42 each); a last round of single-cell moves can.
    const bool blocks = best_start->parity >= 0;
    const int cell_round = blocks ? kCellRoundIterationsPerRobot * robots() : 0;
    search(best_start->state, best_start->parity, std::max(stats_.iterations, searches - cell_round));
    if (blocks) search(best_start->state, -1, searches);
    State& best = best_start->state;
    improve_paths(best, PathEffort{{-1, -1, PathVariant::Kind::kAny}, walks_worth_it()}, true);
    polish_latest(best);
    rebalance_polished(best);
    turn_less(best);
    straighten_paths(best);
    stats_.end_objective = best.objective();
    Plan out = original;
    if (stats_.end_objective > stats_.start_objective + kEps) {  // cannot happen; belt and braces
      stats_.end_objective = stats_.start_objective;
      return out;
    }
    out.partition.owner = best.owner;
    out.paths = best.paths;
    return out;
  }

  const RefineStats& stats() const { return stats_; }

 private:
  double speed(int r) const { return problem_.robots()[static_cast<std::size_t>(r)].speed; }
  /// Robot r's cost of a path, at the request's turn cost and r's speed.
  PathCost cost_for(int r, const CoveragePath& path) const {
    return cost_of(path, options_.turn_cost, speed(r));
  }
  int robots() const { return problem_.robot_count(); }
  std::uint64_t polish_seed(int r) const { return options_.seed + static_cast<std::uint64_t>(r); }
  static double time_of(const State& s, int r) { return s.cost[static_cast<std::size_t>(r)].time; }

  State from_plan(const Plan& plan) const {
    State s;
    s.owner = plan.partition.owner;
    s.paths = plan.paths;
    s.cells.resize(static_cast<std::size_t>(robots()));
    for (int i = 0; i < grid_.size(); ++i) {
      const int r = s.owner[static_cast<std::size_t>(i)];
      if (r >= 0) s.cells[static_cast<std::size_t>(r)].push_back(i);
    }
    for (int r = 0; r < robots(); ++r) {
      s.cost.push_back(cost_for(r, s.paths[static_cast<std::size_t>(r)]));
    }
    s.variant.assign(static_cast<std::size_t>(robots()), PathVariant{0, 1, PathVariant::Kind::kCycles});
    return s;
  }

  /// The compact start's owners; false, owner untouched, when the deadline
  /// passes while the weighted Voronoi split is being tuned.
  bool compact_owners(std::vector<int>& owner) {
    try {
      owner = partition_balanced_voronoi(problem_, deadline_).owner;
      return true;
    } catch (const DeadlineExceeded&) {
      stats_.stopped_by_time = true;
      return false;
    }
  }

  /// Whether n more iterations fit the budget and the deadline.
  bool affords(int n) { return stats_.iterations + n <= budget_ && !out_of_budget(); }

  bool out_of_budget() {
    if (stats_.iterations >= budget_) return true;
    if (deadline_.passed()) {
      stats_.stopped_by_time = true;
      return true;
    }
    return false;
  }

  /// During the search a path is planned the one way that won for its
  /// robot before, which keeps a move's price at two cycle merges.
  /// On polished paths (the balancing round after the polish) the path
  /// is instead repaired from `before`, the robot's path until the move.
  CoveragePath plan_path(int r, const std::vector<int>& cells, const PathVariant& variant,
                         const CoveragePath& before) {
    if (move_polish_kicks_ >= 0) {
      CoveragePath repaired =
          refine_detail::repaired_area_path(grid_, cells, problem_.start_index(r), before,
                                            PolishEffort{move_polish_kicks_, polish_seed(r), 0}, &tables_);
      if (!repaired.cells.empty()) return repaired;
    }
    return planned(r, cells, PathEffort{variant, false}, nullptr);
  }

  /// plan_area_path for robot r, answered from the memo when it was asked
  /// the same before, and from the candidates the finishing re-plan
  /// weighed when they are those it would weigh. `chosen` receives the
  /// variant that won, as there.
  CoveragePath planned(int r, const std::vector<int>& cells, const PathEffort& effort, PathVariant* chosen) {
    if (const PlanMemo::Answer* known = memo_.find(r, cells, effort)) {
      if (chosen != nullptr) *chosen = known->chosen;
      return known->path;
    }
    const AreaPathQuery query{.grid = grid_,
                              .cells = cells,
                              .start = problem_.start_index(r),
                              .turn_cost = options_.turn_cost,
                              .speed = speed(r),
                              .effort = effort,
                              .keep_weighed = false,
                              .tables = &tables_};
    const std::vector<PathChoice>* candidates = weighed_for(r, cells, effort);
    AreaPath planned = candidates != nullptr ? refine_detail::plan_area_path_from(query, *candidates)
                                             : plan_area_path(query);
    PlanMemo::Answer answer{.path = std::move(planned.path), .chosen = planned.chosen};
    if (chosen != nullptr) *chosen = answer.chosen;
    memo_.store(r, cells, effort, answer);
    return std::move(answer.path);
  }

  /// The candidates the finishing re-plan weighed for robot r, when they
  /// are those plan_area_path would weigh for `cells` at `effort` (every
  /// variant, the same walks); null otherwise.
  const std::vector<PathChoice>* weighed_for(int r, const std::vector<int>& cells,
                                             const PathEffort& effort) const {
    const auto i = static_cast<std::size_t>(r);
    const PathVariant& v = effort.variant;
    const bool every_variant = v.parity < 0 && v.rows_first < 0 && v.kind == PathVariant::Kind::kAny;
    if (!every_variant || effort.walks != weighed_walks_ || i >= weighed_.size() || weighed_[i].empty())
      return nullptr;
    return weighed_cells_[i] == cells ? &weighed_[i] : nullptr;
  }

  /// Each sub-area as it is, with the best path found at this effort;
  /// `remember` keeps every candidate's cost for turn_less and the polish.
  void improve_paths(State& s, const PathEffort& effort, bool remember = false) {
    if (remember) {
      weighed_.assign(static_cast<std::size_t>(robots()), {});
      weighed_cells_.assign(static_cast<std::size_t>(robots()), {});
      weighed_walks_ = effort.walks;
    }
    for (int r = 0; r < robots(); ++r) {
      if (out_of_budget()) return;
      const auto i = static_cast<std::size_t>(r);
      replan(s, r, effort, remember ? &weighed_[i] : nullptr);
      if (remember) weighed_cells_[i] = s.cells[i];
    }
  }

  /// Robot r's sub-area planned again at `effort`; the path replaces r's
  /// when better_within(..., effort.turns_within) says so (plain better()
  /// when turns_within is 0). One iteration.
  void replan(State& s, int r, const PathEffort& effort, std::vector<PathChoice>* weighed = nullptr) {
    ++stats_.iterations;
    const auto i = static_cast<std::size_t>(r);
    // Candidates to remember are planned afresh: the memo keeps answers only.
    CoveragePath path;
    if (weighed != nullptr) {
      AreaPath planned = plan_area_path(AreaPathQuery{.grid = grid_,
                                                      .cells = s.cells[i],
                                                      .start = problem_.start_index(r),
                                                      .turn_cost = options_.turn_cost,
                                                      .speed = speed(r),
                                                      .effort = effort,
                                                      .keep_weighed = true,
                                                      .tables = &tables_});
      path = std::move(planned.path);
      s.variant[i] = planned.chosen;
      *weighed = std::move(planned.weighed);
    } else {
      path = planned(r, s.cells[i], effort, &s.variant[i]);
    }
    const PathCost cost = cost_for(r, path);
    if (better_within(cost, s.cost[i], effort.turns_within)) {
      s.paths[i] = std::move(path);
      s.cost[i] = cost;
      ++stats_.accepted;
    }
  }

  /// replan() without a polish, answered from the candidates the
  /// finishing re-plan weighed when they are those `effort` would weigh
  /// (weighed_for): the same choice, with one candidate planned instead of
  /// all of them (on 512x512 with 64 robots the fewest-turns pass cost half
  /// a second). False when it cannot.
  bool replan_from_weighed(State& s, int r, const PathEffort& effort) {
    const auto i = static_cast<std::size_t>(r);
    const std::vector<PathChoice>* candidates = weighed_for(r, s.cells[i], effort);
    if (candidates == nullptr) return false;
    ++stats_.iterations;
    const PathChoice* best = refine_detail::best_choice(*candidates, effort.turns_within);
    s.variant[i] = best->variant;
    if (better_within(best->cost, s.cost[i], effort.turns_within)) {
      s.paths[i] = refine_detail::rebuilt_area_path(grid_, s.cells[i], problem_.start_index(r), *best);
      s.cost[i] = cost_for(r, s.paths[i]);
      ++stats_.accepted;
    }
    return true;
  }

  /// Whether the finishing re-plans try matched cycles and the rotation
  /// walk too: on sub-areas too large to polish they cost seconds on a
  /// 512x512 map and win little over cycle merging.
  bool walks_worth_it() const { return grid_.free_count() <= refine_detail::kMaxPolishCells * robots(); }

  /// The latest robot's path is shortened by an iterated local search,
  /// then the next latest one's, until the latest robot is one already
  /// polished: the others finish sooner anyway, and keep paths that turn
  /// less.
  void polish_latest(State& s) {
    polished_.assign(static_cast<std::size_t>(robots()), 0);
    for (;;) {
      if (out_of_budget()) return;
      int r = 0;
      for (int q = 1; q < robots(); ++q) {
        if (time_of(s, q) > time_of(s, r)) r = q;
      }
      const auto i = static_cast<std::size_t>(r);
      if (polished_[i] != 0) return;
      polished_[i] = 1;
      replan(s, r, PathEffort{{-1, -1, PathVariant::Kind::kAny}, true, 0.0, kPolishKicks, polish_seed(r)});
    }
  }

  /// Polishing shortens some paths more than others, so the balance the
  /// search found is off again: a short balancing round follows in which
  /// every re-planned path is polished too (with fewer kicks, as each move
  /// pays for two).
  void rebalance_polished(State& s) {
    const int saved_budget = budget_;
    budget_ = std::min(budget_, stats_.iterations + rebalance_moves());
    move_polish_kicks_ = kRebalanceKicks;
    balance(s);
    move_polish_kicks_ = -1;
    budget_ = saved_budget;
    polish_latest(s);
  }

  /// Moves of the balancing round on polished paths: a polish costs about
  /// the square of its sub-area's cells, so large sub-areas get fewer.
  int rebalance_moves() const {
    const double mean_area =
        std::max(1.0, static_cast<double>(grid_.free_count()) / static_cast<double>(robots()));
    const double by_work = kRebalanceWork / (mean_area * mean_area);
    return static_cast<int>(std::min<double>(kRebalanceMovesPerRobot * robots(), by_work));
  }

  /// The makespan is set by the robot that finishes last; every other
  /// robot whose path was not polished takes the path that turns least
  /// among those that finish by then. A polished robot keeps its walk:
  /// polishing it again only as far as the makespan needs cost paper-b 7 %
  /// of its instructions, and took out 0.04 % of the turns once straighten
  /// follows (66 runs, 22 maps x 3 seeds).
  void turn_less(State& s) {
    const double makespan = s.objective();
    for (int r = 0; r < robots(); ++r) {
      if (out_of_budget()) return;
      if (polished_[static_cast<std::size_t>(r)] != 0) continue;
      const PathEffort effort{
          {-1, -1, PathVariant::Kind::kAny}, walks_worth_it(), makespan, -1, polish_seed(r)};
      if (!replan_from_weighed(s, r, effort)) replan(s, r, effort);
    }
  }

  /// Last, every path is rewired where that saves turns at the same length
  /// and cells (straighten): the planners weigh turns only among paths they
  /// make whole, and a polished walk's order ignores them.
  void straighten_paths(State& s) {
    for (int r = 0; r < robots(); ++r) {
      if (deadline_.passed()) {
        stats_.stopped_by_time = true;
        return;
      }
      CoveragePath& path = s.paths[static_cast<std::size_t>(r)];
      const std::int64_t work = kStraightenWorkPerCell * static_cast<std::int64_t>(path.cells.size());
      const refine_detail::StraightenStats done = refine_detail::straighten(path, work);
      if (done.moves == 0) continue;
      stats_.turns_straightened += done.turns_removed;
      s.cost[static_cast<std::size_t>(r)] = cost_for(r, path);
    }
  }

  /// Balancing, then random hand-overs each followed by balancing again,
  /// until `limit` iterations have been spent in all.
  void search(State& s, int parity, int limit) {
    parity_ = parity;
    const int saved_budget = budget_;
    budget_ = std::min(budget_, limit);
    balance(s);
    for (int kick = 0; kick < kKicksPerRobot * robots() && !out_of_budget(); ++kick) {
      kick_once(s);
      balance(s);
    }
    budget_ = saved_budget;
  }

  /// The alignment (2 * row parity + column parity) with the most 2x2
  /// blocks of free cells.
  int best_block_parity() const {
    std::array<int, 4> whole{};
    for (int r = 0; r + 1 < grid_.rows(); ++r) {
      for (int c = 0; c + 1 < grid_.cols(); ++c) {
        if (grid_.is_free(Cell{r, c}) && grid_.is_free(Cell{r, c + 1}) && grid_.is_free(Cell{r + 1, c}) &&
            grid_.is_free(Cell{r + 1, c + 1})) {
          ++whole[static_cast<std::size_t>((r % 2) * 2 + c % 2)];
        }
      }
    }
    return static_cast<int>(std::max_element(whole.begin(), whole.end()) - whole.begin());
  }

  /// Free cells of the block of `parity` that holds cell i.
  std::array<int, 4> block_of(int i, int parity, int& count) const {
    const Cell c = grid_.cell(i);
    const int r0 = c.row - ((c.row - parity / 2) % 2 + 2) % 2;
    const int c0 = c.col - ((c.col - parity % 2) % 2 + 2) % 2;
    std::array<int, 4> out{};
    count = 0;
    for (int dr = 0; dr < 2; ++dr) {
      for (int dc = 0; dc < 2; ++dc) {
        const Cell x{r0 + dr, c0 + dc};
        if (grid_.is_free(x)) out[static_cast<std::size_t>(count++)] = grid_.index(x);
      }
    }
    return out;
  }

  /// Gives every block of `parity` wholly to one robot (the one holding a
  /// start in it, else the one holding most of it), then hands cells cut
  /// off from their robot's start to the robot next to them.
  void square_up(State& s, int parity) {
    std::vector<int> start_owner(static_cast<std::size_t>(grid_.size()), -1);
    for (int r = 0; r < robots(); ++r) start_owner[static_cast<std::size_t>(problem_.start_index(r))] = r;
    for (int r = -(parity / 2); r < grid_.rows(); r += 2) {
      for (int c = -(parity % 2); c < grid_.cols(); c += 2) {
        std::array<int, 4> block{};
        int count = 0;
        for (const Cell x : {Cell{r, c}, Cell{r, c + 1}, Cell{r + 1, c}, Cell{r + 1, c + 1}}) {
          if (grid_.is_free(x)) block[static_cast<std::size_t>(count++)] = grid_.index(x);
        }
        if (count == 0) continue;
        int winner = -1;
        int starts = 0;
        std::array<int, 4> votes{};
        for (int k = 0; k < count; ++k) {
          const int cell = block[static_cast<std::size_t>(k)];
          if (start_owner[static_cast<std::size_t>(cell)] >= 0) {
            winner = start_owner[static_cast<std::size_t>(cell)];
            ++starts;
          }
          for (int m = 0; m < count; ++m) {
            if (s.owner[static_cast<std::size_t>(block[static_cast<std::size_t>(m)])] ==
                s.owner[static_cast<std::size_t>(cell)])
              ++votes[static_cast<std::size_t>(k)];
          }
        }
        if (starts > 1) continue;
        if (winner < 0) {
          const auto k = static_cast<std::size_t>(std::max_element(votes.begin(), votes.begin() + count) -
                                                  votes.begin());
          winner = s.owner[static_cast<std::size_t>(block[k])];
        }
        for (int k = 0; k < count; ++k)
          s.owner[static_cast<std::size_t>(block[static_cast<std::size_t>(k)])] = winner;
      }
    }
    reconnect(s);
    for (auto& cells : s.cells) cells.clear();
    for (int i = 0; i < grid_.size(); ++i) {
      const int r = s.owner[static_cast<std::size_t>(i)];
      if (r >= 0) s.cells[static_cast<std::size_t>(r)].push_back(i);
    }
    for (int r = 0; r < robots(); ++r) {
      ++stats_.iterations;
      s.paths[static_cast<std::size_t>(r)] = planned(r, s.cells[static_cast<std::size_t>(r)],
                                                     PathEffort{{parity, -1, PathVariant::Kind::kAny}, true},
                                                     &s.variant[static_cast<std::size_t>(r)]);
      s.cost[static_cast<std::size_t>(r)] = cost_for(r, s.paths[static_cast<std::size_t>(r)]);
    }
  }

  /// Cells not connected to their owner's start go to the owner of the
  /// connected cell a breadth-first search from all connected cells
  /// reaches them from, which keeps every sub-area connected.
  void reconnect(State& s) {
    std::vector<char> reached(static_cast<std::size_t>(grid_.size()), 0);
    std::vector<int> queue;
    std::array<int, 4> next{};
    for (int r = 0; r < robots(); ++r) {
      const int start = problem_.start_index(r);
      std::size_t head = queue.size();
      queue.push_back(start);
      reached[static_cast<std::size_t>(start)] = 1;
      for (; head < queue.size(); ++head) {
        const int n = grid_.free_neighbours(queue[head], next);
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
      const int n = grid_.free_neighbours(i, next);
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

  /// Robots whose sub-areas touch r's, soonest to finish first.
  std::vector<int> neighbours(const State& s, int r) const {
    std::vector<char> seen(static_cast<std::size_t>(robots()), 0);
    std::vector<int> out;
    std::array<int, 4> next{};
    for (int c : s.cells[static_cast<std::size_t>(r)]) {
      const int n = grid_.free_neighbours(c, next);
      for (int k = 0; k < n; ++k) {
        const int q = s.owner[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])];
        if (q >= 0 && q != r && seen[static_cast<std::size_t>(q)] == 0) {
          seen[static_cast<std::size_t>(q)] = 1;
          out.push_back(q);
        }
      }
    }
    std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return time_of(s, a) < time_of(s, b); });
    return out;
  }

  /// Rounds of pairwise balancing, latest robot first, until a round
  /// accepts nothing. A move is kept only when the later of the two robots
  /// finishes sooner than before (or as soon, with less work in all), so
  /// the makespan never rises.
  void balance(State& s) {
    for (;;) {
      bool moved = false;
      std::vector<int> order(static_cast<std::size_t>(robots()));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return time_of(s, a) > time_of(s, b); });
      for (int a : order) {
        for (int b : neighbours(s, a)) {
          if (time_of(s, b) >= time_of(s, a) - kEps) break;
          if (balance_pair(s, a, b)) {
            moved = true;
            break;
          }
          if (out_of_budget()) return;
        }
        if (out_of_budget()) return;
        // Chains only for the latest robot: for the others they cost more
        // re-planning than the balance they buy.
        if (!moved && time_of(s, a) >= s.objective() - kEps && balance_along_chain(s, a)) moved = true;
        if (out_of_budget()) return;
      }
      if (!moved) return;
    }
  }

  /// Cells worth moving from a to b: the share that would even out their
  /// times if each cell costs what it costs now on average.
  static int transfer_estimate(const State& s, int a, int b) {
    const double per_a = time_of(s, a) / static_cast<double>(s.cells[static_cast<std::size_t>(a)].size());
    const double per_b = time_of(s, b) / static_cast<double>(s.cells[static_cast<std::size_t>(b)].size());
    const double k = (time_of(s, a) - time_of(s, b)) / (per_a + per_b);
    return std::clamp(static_cast<int>(k), 1,
                      static_cast<int>(s.cells[static_cast<std::size_t>(a)].size()) - 1);
  }

  bool balance_pair(State& s, int a, int b) {
    if (s.cells[static_cast<std::size_t>(a)].size() < 2) return false;
    for (int k = transfer_estimate(s, a, b); k >= 1; k /= 2) {
      if (out_of_budget()) return false;
      const bool blob = std::uniform_int_distribution<int>(0, 1)(rng_) == 1;
      std::optional<Move> move = propose(s, a, b, k, blob);
      if (!move) return false;
      ++stats_.iterations;
      const double before = std::max(time_of(s, a), time_of(s, b));
      if (!price(s, *move, before + kEps)) continue;
      const double after = std::max(move->donor_cost.time, move->receiver_cost.time);
      const bool evener = after <= before + kEps && move->donor_cost.time + move->receiver_cost.time <
                                                        time_of(s, a) + time_of(s, b) - kEps;
      if (after < before - kEps || evener) {
        commit(s, std::move(*move));
        return true;
      }
    }
    return false;
  }

  /// When every neighbour of a finishes nearly as late as a, no pair move
  /// helps: cells then move along a chain a -> b1 -> ... -> c of adjacent
  /// sub-areas to one that finishes clearly sooner, each robot on it giving
  /// about as much as it gets. Kept when every robot on the chain finishes
  /// sooner than a did, so the makespan never rises.
  bool balance_along_chain(State& s, int a) {
    // A chain that failed is not tried again until some move changed the
    // plan: the retries would burn the budget on the same dead end.
    if (chain_failed_at_ == moves_committed_ && chain_failed_robot_ == a) return false;
    chain_failed_at_ = moves_committed_;
    chain_failed_robot_ = a;
    const std::vector<int> chain = chain_to_sooner(s, a);
    if (chain.size() < 3) return false;
    for (int k = transfer_estimate(s, a, chain.back()); k >= 1; k /= 2) {
      if (out_of_budget()) return false;
      const bool blob = std::uniform_int_distribution<int>(0, 1)(rng_) == 1;
      std::optional<State> next = hand_along(s, chain, k, blob);
      if (!next) return false;
      stats_.iterations += static_cast<int>(chain.size() / 2);
      if (plan_chain(s, *next, chain, time_of(s, a) - kEps)) {
        ++stats_.accepted;
        ++moves_committed_;
        s = std::move(*next);
        return true;
      }
    }
    return false;
  }

  /// The fewest-hops chain from a, through robots that finish sooner than
  /// a, to one that finishes sooner by more than a block's worth of a's
  /// time; only a-b-c or longer, since direct neighbours were tried.
  std::vector<int> chain_to_sooner(const State& s, int a) const {
    const double per_cell = time_of(s, a) / static_cast<double>(s.cells[static_cast<std::size_t>(a)].size());
    const double gap = per_cell * (parity_ >= 0 ? kChainGapCells * 4 : kChainGapCells);
    std::vector<int> parent(static_cast<std::size_t>(robots()), -2);
    parent[static_cast<std::size_t>(a)] = -1;
    std::vector<int> queue{a};
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int r = queue[h];
      for (int q : neighbours(s, r)) {
        if (parent[static_cast<std::size_t>(q)] != -2 || time_of(s, q) >= time_of(s, a) - kEps) continue;
        parent[static_cast<std::size_t>(q)] = r;
        if (r != a && time_of(s, q) < time_of(s, a) - gap) {
          std::vector<int> chain;
          for (int v = q; v != -1; v = parent[static_cast<std::size_t>(v)]) chain.push_back(v);
          std::reverse(chain.begin(), chain.end());
          return chain;
        }
        queue.push_back(q);
      }
    }
    return {};
  }

  /// s with about k cells handed over along every link of the chain, the
  /// donor end first (plan_chain plans the paths); none when a link has no
  /// cell to give.
  std::optional<State> hand_along(const State& s, const std::vector<int>& chain, int k, bool blob) {
    State next = s;
    for (std::size_t h = 0; h + 1 < chain.size(); ++h) {
      const int from = chain[h];
      const int to = chain[h + 1];
      int taken = 0;
      std::vector<int> moved;
      // A link that would cut a large part of its sub-area off (and so pass
      // it on whole) is tried again from another seed: the chain is meant
      // to shift a few cells, not to empty a robot in the middle.
      for (int attempt = 0; attempt < kChainSeedTries; ++attempt) {
        moved = pick_cells(next, from, to, k, blob || attempt > 0, taken);
        if (moved.size() <= 2 * static_cast<std::size_t>(k) + 4) break;
        moved.clear();
      }
      if (moved.empty()) return std::nullopt;
      auto [donor, receiver] = cells_after(next, from, to, moved, taken);
      next.cells[static_cast<std::size_t>(from)] = std::move(donor);
      next.cells[static_cast<std::size_t>(to)] = std::move(receiver);
      for (int c : moved) next.owner[static_cast<std::size_t>(c)] = to;
    }
    return next;
  }

  /// Plans the paths of the chain's robots in `next`, the receiving end
  /// first (it gains cells, so it fails most): true when every one
  /// finishes before `limit`, false at the first that does not.
  bool plan_chain(const State& s, State& next, const std::vector<int>& chain, double limit) {
    for (const int r : chain) {
      if (at_least_time(r, next.cells[static_cast<std::size_t>(r)]) >= limit) return false;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const auto i = static_cast<std::size_t>(*it);
      next.paths[i] = plan_path(*it, next.cells[i], next.variant[i], s.paths[i]);
      next.cost[i] = cost_for(*it, next.paths[i]);
      if (next.cost[i].time >= limit) return false;
    }
    return true;
  }

  /// A random small hand-over between two neighbours, kept when neither of
  /// them ends up the latest robot: it reshapes boundaries the balancing
  /// is stuck on without raising the makespan.
  void kick_once(State& s) {
    const int a = std::uniform_int_distribution<int>(0, robots() - 1)(rng_);
    const std::vector<int> near = neighbours(s, a);
    if (near.empty() || s.cells[static_cast<std::size_t>(a)].size() < 2) return;
    const int b = near[static_cast<std::size_t>(
        std::uniform_int_distribution<int>(0, static_cast<int>(near.size()) - 1)(rng_))];
    const int k = std::uniform_int_distribution<int>(1, 6)(rng_);
    std::optional<Move> move = propose(s, a, b, k, true);
    if (!move) return;
    ++stats_.iterations;
    if (!price(s, *move, s.objective() - kEps)) return;
    if (std::max(move->donor_cost.time, move->receiver_cost.time) < s.objective() - kEps)
      commit(s, std::move(*move));
  }

  int fresh_stamp() { return ++epoch_; }

  bool adjacent(int i, int j) const {
    const Cell a = grid_.cell(i);
    const Cell b = grid_.cell(j);
    return std::abs(a.row - b.row) + std::abs(a.col - b.col) == 1;
  }

  /// Up to about k cells of a next to b's sub-area (one blob grown from a
  /// random boundary cell, or a band along the whole boundary; whole
  /// blocks when the search keeps blocks whole), never a's start, plus
  /// whatever of a that would cut off from its start; none when a has no
  /// cell to give. The move's cells only: price() plans its paths.
  std::optional<Move> propose(const State& s, int a, int b, int k, bool blob) {
    int taken = 0;
    std::vector<int> moved = pick_cells(s, a, b, k, blob, taken);
    if (moved.empty()) return std::nullopt;
    Move move;
    move.donor = a;
    move.receiver = b;
    std::tie(move.donor_cells, move.receiver_cells) = cells_after(s, a, b, moved, taken);
    move.moved = std::move(moved);
    return move;
  }

  /// The cells propose() hands over, stamped `taken`; empty when a has
  /// none to give without giving all.
  std::vector<int> pick_cells(const State& s, int a, int b, int k, bool blob, int& taken) {
    const int start = problem_.start_index(a);
    std::vector<int> seeds;
    std::array<int, 4> next{};
    for (int c : s.cells[static_cast<std::size_t>(a)]) {
      if (c == start) continue;
      const int n = grid_.free_neighbours(c, next);
      for (int m = 0; m < n; ++m) {
        if (s.owner[static_cast<std::size_t>(next[static_cast<std::size_t>(m)])] == b) {
          seeds.push_back(c);
          break;
        }
      }
    }
    if (seeds.empty()) return {};
    if (blob)
      seeds = {seeds[static_cast<std::size_t>(
          std::uniform_int_distribution<int>(0, static_cast<int>(seeds.size()) - 1)(rng_))]};
    taken = fresh_stamp();
    const int queued = fresh_stamp();
    auto owned_by_a = [&](int j) { return j != start && s.owner[static_cast<std::size_t>(j)] == a; };
    std::vector<int> moved;
    std::vector<int> frontier = seeds;
    for (int c : seeds) stamp_[static_cast<std::size_t>(c)] = queued;
    for (std::size_t h = 0; h < frontier.size() && static_cast<int>(moved.size()) < k; ++h) {
      const int c = frontier[h];
      if (stamp_[static_cast<std::size_t>(c)] == taken) continue;
      std::array<int, 4> group{c};
      int count = 1;
      if (parity_ >= 0) {
        int in_block = 0;
        const std::array<int, 4> block = block_of(c, parity_, in_block);
        // Mates join only next to a cell already in the group, so the
        // moved cells stay connected to b.
        for (int pass = 0; pass < 2; ++pass) {
          for (int m = 0; m < in_block; ++m) {
            const int j = block[static_cast<std::size_t>(m)];
            const bool in_group = std::find(group.begin(), group.begin() + count, j) != group.begin() + count;
            if (in_group || !owned_by_a(j) || stamp_[static_cast<std::size_t>(j)] == taken) continue;
            for (int g = 0; g < count; ++g) {
              if (adjacent(j, group[static_cast<std::size_t>(g)])) {
                group[static_cast<std::size_t>(count++)] = j;
                break;
              }
            }
          }
        }
      }
      for (int g = 0; g < count; ++g) {
        stamp_[static_cast<std::size_t>(group[static_cast<std::size_t>(g)])] = taken;
        moved.push_back(group[static_cast<std::size_t>(g)]);
      }
      for (int g = 0; g < count; ++g) {
        const int n = grid_.free_neighbours(group[static_cast<std::size_t>(g)], next);
        for (int m = 0; m < n; ++m) {
          const int j = next[static_cast<std::size_t>(m)];
          const int st = stamp_[static_cast<std::size_t>(j)];
          if (owned_by_a(j) && st != taken && st != queued) {
            stamp_[static_cast<std::size_t>(j)] = queued;
            frontier.push_back(j);
          }
        }
      }
    }
    add_cut_off(s, a, start, taken, moved);
    if (moved.size() >= s.cells[static_cast<std::size_t>(a)].size()) return {};
    return moved;
  }

  /// Cells of a no longer connected to its start once `moved` (stamped
  /// `taken`) leaves: they border the moved cells, so b takes them too.
  void add_cut_off(const State& s, int a, int start, int taken, std::vector<int>& moved) {
    const int reached = fresh_stamp();
    std::vector<int> queue{start};
    stamp_[static_cast<std::size_t>(start)] = reached;
    std::array<int, 4> next{};
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int n = grid_.free_neighbours(queue[h], next);
      for (int m = 0; m < n; ++m) {
        const int j = next[static_cast<std::size_t>(m)];
        const int st = stamp_[static_cast<std::size_t>(j)];
        if (s.owner[static_cast<std::size_t>(j)] == a && st != taken && st != reached) {
          stamp_[static_cast<std::size_t>(j)] = reached;
          queue.push_back(j);
        }
      }
    }
    for (int c : s.cells[static_cast<std::size_t>(a)]) {
      const int st = stamp_[static_cast<std::size_t>(c)];
      if (st != taken && st != reached) {
        stamp_[static_cast<std::size_t>(c)] = taken;
        moved.push_back(c);
      }
    }
  }

  /// a's and b's cells, both ascending, once `moved` (stamped `taken`)
  /// has gone from a to b.
  std::pair<std::vector<int>, std::vector<int>> cells_after(const State& s, int a, int b,
                                                            const std::vector<int>& moved, int taken) const {
    std::vector<int> donor;
    for (int c : s.cells[static_cast<std::size_t>(a)]) {
      if (stamp_[static_cast<std::size_t>(c)] != taken) donor.push_back(c);
    }
    std::vector<int> receiver = s.cells[static_cast<std::size_t>(b)];
    receiver.insert(receiver.end(), moved.begin(), moved.end());
    std::sort(receiver.begin(), receiver.end());
    return {std::move(donor), std::move(receiver)};
  }

  /// A floor on robot r's time over `cells`, known without planning: a
  /// covering path is as long as its cells at least, and turns only add
  /// to its time (turn_cost >= 0). A move that would pass on a large
  /// cut-off part of the donor fails on it unplanned (paper-b-1's round on
  /// polished paths offered a robot that could take 250 cells 439, and
  /// polishing those costs thrice a usual move).
  double at_least_time(int r, const std::vector<int>& cells) const {
    return static_cast<double>(cells.size()) / speed(r);
  }

  /// Plans the move's two paths, the receiver's first: false, with the
  /// donor's left unplanned, when the receiver alone finishes later than
  /// `limit`, as no caller keeps such a move (most rejected moves give too
  /// much, and each path planned is a cycle merge or a polish).
  bool price(const State& s, Move& move, double limit) {
    const auto a = static_cast<std::size_t>(move.donor);
    const auto b = static_cast<std::size_t>(move.receiver);
    if (at_least_time(move.receiver, move.receiver_cells) > limit) return false;
    move.receiver_path = plan_path(move.receiver, move.receiver_cells, s.variant[b], s.paths[b]);
    move.receiver_cost = cost_for(move.receiver, move.receiver_path);
    if (move.receiver_cost.time > limit) return false;
    move.donor_path = plan_path(move.donor, move.donor_cells, s.variant[a], s.paths[a]);
    move.donor_cost = cost_for(move.donor, move.donor_path);
    return true;
  }

  void commit(State& s, Move move) {
    ++stats_.accepted;
    ++moves_committed_;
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

  const Problem& problem_;
  const Grid& grid_;
  const PlanOptions& options_;
  Deadline deadline_;
  std::mt19937_64 rng_;
  std::vector<int> stamp_;
  int epoch_ = 0;
  int budget_ = 0;
  int parity_ = -1;  ///< block alignment moves keep whole, -1 for single cells
  long long moves_committed_ = 0;
  long long chain_failed_at_ = -1;  ///< moves_committed_ when a chain from chain_failed_robot_ last failed
  int chain_failed_robot_ = -1;
  int move_polish_kicks_ = -1;  ///< polish kicks for paths re-planned by moves, -1 for none
  std::vector<char> polished_;  ///< per robot, whether polish_latest polished its path
  /// Per robot, the candidates the finishing re-plan weighed, and the cells
  /// they were planned for.
  std::vector<std::vector<PathChoice>> weighed_;
  std::vector<std::vector<int>> weighed_cells_;
  bool weighed_walks_ = false;  ///< whether those candidates include the walks
  PlanMemo memo_;
  refine_detail::DistanceCache tables_;  ///< the polishes' distance tables
  RefineStats stats_;
};

}  // namespace

Plan refine(const Problem& problem, const Plan& plan, const PlanOptions& options, const Deadline& deadline,
            RefineStats* stats) {
  Refiner refiner(problem, options, refine_deadline(options, deadline));
  Plan out = refiner.run(plan);
  if (stats != nullptr) *stats = refiner.stats();
  return out;
}

}  // namespace gridsweep
