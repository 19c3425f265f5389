#include "core/lanes/sharing.hpp"

#include <algorithm>
#include <cstdlib>
#include <queue>
#include <set>
#include <tuple>

namespace gridsweep::lanes {

namespace {

/// A piece of a lane: cells [begin, end) along it.
struct Piece {
  Lane lane;
  int begin = 0;
  int end = 0;
  int region = 0;
  int prev = -1;  ///< the piece before it on its lane, -1 at the lane's beginning
  int next = -1;
  int size() const { return end - begin; }
  Cell middle() const { return lane.at((begin + end) / 2); }
};

/// Where a lane of `length` cells is cut: nearly equal pieces of at most
/// `longest` cells, and between any two starts that would share one; with
/// `start_alone`, on both sides of each start instead.
std::vector<int> cuts_of(int length, int longest, std::vector<int> starts, bool start_alone) {
  const int count = (length + longest - 1) / longest;
  std::vector<int> cuts;
  for (int k = 1; k < count; ++k)
    cuts.push_back(static_cast<int>(static_cast<long long>(length) * k / count));
  std::sort(starts.begin(), starts.end());
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int s = starts[k];
    if (start_alone) {
      if (s > 0) cuts.push_back(s);
      if (s + 1 < length) cuts.push_back(s + 1);
    } else if (k > 0) {
      const int a = starts[k - 1];
      const bool apart = std::any_of(cuts.begin(), cuts.end(), [&](int c) { return c > a && c <= s; });
      if (!apart) cuts.push_back((a + s + 1) / 2);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(length);
  return cuts;
}

class Sharing {
 public:
  Sharing(const Problem& problem, const Decomposition& d, const ShareParams& params)
      : problem_(problem), params_(params) {
    cut_pieces(d);
    link_neighbours();
    const auto n = static_cast<std::size_t>(problem.robot_count());
    owner_.assign(pieces_.size(), -1);
    cells_.assign(n, 0);
    runs_.assign(n, 0);
    owned_.assign(n, {});
    frontier_.assign(n, {});
    for (int r = 0; r < problem.robot_count(); ++r) {
      start_piece_.push_back(piece_of_[static_cast<std::size_t>(problem.start_index(r))]);
    }
  }

  Partition run(const Deadline& deadline) {
    grow(deadline);
    balance(deadline);
    Partition out;
    out.owner.assign(piece_of_.size(), kNoOwner);
    for (std::size_t i = 0; i < piece_of_.size(); ++i) {
      if (piece_of_[i] >= 0) out.owner[i] = owner_[static_cast<std::size_t>(piece_of_[i])];
    }
    return out;
  }

 private:
  void cut_pieces(const Decomposition& d) {
    const Grid& grid = problem_.grid();
    piece_of_.assign(static_cast<std::size_t>(grid.size()), -1);
    std::vector<bool> is_start(static_cast<std::size_t>(grid.size()), false);
    for (const int s : problem_.start_indices()) is_start[static_cast<std::size_t>(s)] = true;
    for (std::size_t region = 0; region < d.regions.size(); ++region) {
      for (const Lane& lane : runs_of(grid, d.regions[region].cells, d.regions[region].axis)) {
        std::vector<int> starts;
        for (int k = 0; k < lane.length; ++k) {
          if (is_start[static_cast<std::size_t>(grid.index(lane.at(k)))]) starts.push_back(k);
        }
        int begin = 0;
        for (const int end :
             cuts_of(lane.length, std::max(1, params_.piece_length), starts, params_.start_alone)) {
          const int id = static_cast<int>(pieces_.size());
          Piece piece{lane, begin, end, static_cast<int>(region), begin > 0 ? id - 1 : -1, -1};
          if (begin > 0) pieces_.back().next = id;
          pieces_.push_back(piece);
          for (int k = begin; k < end; ++k) piece_of_[static_cast<std::size_t>(grid.index(lane.at(k)))] = id;
          begin = end;
        }
      }
    }
  }

  void link_neighbours() {
    const Grid& grid = problem_.grid();
    std::vector<std::set<int>> sets(pieces_.size());
    for (int i = 0; i < grid.size(); ++i) {
      const int a = piece_of_[static_cast<std::size_t>(i)];
      if (a < 0) continue;
      const Cell c = grid.cell(i);
      for (const Cell step : {Cell{0, 1}, Cell{1, 0}}) {
        const Cell o{c.row + step.row, c.col + step.col};
        if (!grid.contains(o)) continue;
        const int b = piece_of_[static_cast<std::size_t>(grid.index(o))];
        if (b < 0 || b == a) continue;
        sets[static_cast<std::size_t>(a)].insert(b);
        sets[static_cast<std::size_t>(b)].insert(a);
      }
    }
    neighbours_.reserve(sets.size());
    for (const auto& s : sets) neighbours_.emplace_back(s.begin(), s.end());
  }

  double speed(int r) const { return problem_.robots()[static_cast<std::size_t>(r)].speed; }
  double time_of(int r, int cells, int runs) const {
    return (cells + params_.turn_cost * 2.0 * std::max(runs - 1, 0)) / speed(r);
  }
  double time_of(int r) const {
    return time_of(r, cells_[static_cast<std::size_t>(r)], runs_[static_cast<std::size_t>(r)]);
  }
  bool owns(int r, int piece) const { return piece >= 0 && owner_[static_cast<std::size_t>(piece)] == r; }

  /// How the robot's runs change when it takes the piece (+1) or gives it (-1).
  int runs_change(int r, int piece, int sign) const {
    const Piece& p = pieces_[static_cast<std::size_t>(piece)];
    const int joined = (owns(r, p.prev) ? 1 : 0) + (owns(r, p.next) ? 1 : 0);
    return sign * (1 - joined);
  }

  void take(int r, int piece) {
    runs_[static_cast<std::size_t>(r)] += runs_change(r, piece, +1);
    cells_[static_cast<std::size_t>(r)] += pieces_[static_cast<std::size_t>(piece)].size();
    owner_[static_cast<std::size_t>(piece)] = r;
    owned_[static_cast<std::size_t>(r)].insert(piece);
    for (const int n : neighbours_[static_cast<std::size_t>(piece)]) {
      if (owner_[static_cast<std::size_t>(n)] < 0) frontier_[static_cast<std::size_t>(r)].insert(n);
    }
  }

  void give(int r, int piece) {
    owner_[static_cast<std::size_t>(piece)] = -1;
    owned_[static_cast<std::size_t>(r)].erase(piece);
    cells_[static_cast<std::size_t>(r)] -= pieces_[static_cast<std::size_t>(piece)].size();
    runs_[static_cast<std::size_t>(r)] += runs_change(r, piece, -1);
  }

  /// Lower is better: pieces on the robot's own lanes, then beside them in
  /// the same region (both alike unless params_.lanes_first), then any;
  /// nearer its start; then by index.
  std::tuple<int, int, int> rank(int r, int piece) const {
    const Piece& p = pieces_[static_cast<std::size_t>(piece)];
    int tier = 2;
    if (owns(r, p.prev) || owns(r, p.next)) {
      tier = 0;
    } else {
      for (const int n : neighbours_[static_cast<std::size_t>(piece)]) {
        const Piece& q = pieces_[static_cast<std::size_t>(n)];
        if (owns(r, n) && q.region == p.region && std::abs(q.lane.across() - p.lane.across()) == 1) tier = 1;
      }
    }
    // Growing round the start instead: pieces on or beside its lanes alike.
    if (!params_.lanes_first && tier == 1) tier = 0;
    const Cell start = problem_.robots()[static_cast<std::size_t>(r)].start;
    const Cell m = p.middle();
    return {tier, std::abs(m.row - start.row) + std::abs(m.col - start.col), piece};
  }

  /// The best unowned piece next to the robot's share, -1 when none.
  int next_piece(int r) {
    auto& frontier = frontier_[static_cast<std::size_t>(r)];
    for (auto it = frontier.begin(); it != frontier.end();) {
      it = owner_[static_cast<std::size_t>(*it)] >= 0 ? frontier.erase(it) : std::next(it);
    }
    int best = -1;
    std::tuple<int, int, int> best_rank{};
    for (const int piece : frontier) {
      const auto ranked = rank(r, piece);
      if (best < 0 || ranked < best_rank) {
        best = piece;
        best_rank = ranked;
      }
    }
    return best;
  }

  void grow(const Deadline& deadline) {
    using Entry = std::pair<double, int>;  // time, robot: the soonest first
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int r = 0; r < problem_.robot_count(); ++r) {
      take(r, start_piece_[static_cast<std::size_t>(r)]);
      queue.emplace(time_of(r), r);
    }
    int steps = 0;
    while (!queue.empty()) {
      if ((++steps & 255) == 0) deadline.check();
      const auto [time, r] = queue.top();
      queue.pop();
      if (time != time_of(r)) continue;
      const int piece = next_piece(r);
      if (piece < 0) continue;
      take(r, piece);
      queue.emplace(time_of(r), r);
    }
  }

  /// Whether the robot's share stays connected without `piece`.
  bool connected_without(int r, int piece) {
    const auto& owned = owned_[static_cast<std::size_t>(r)];
    seen_.resize(pieces_.size(), 0);
    ++stamp_;
    std::vector<int> stack{start_piece_[static_cast<std::size_t>(r)]};
    seen_[static_cast<std::size_t>(stack.front())] = stamp_;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      for (const int n : neighbours_[static_cast<std::size_t>(at)]) {
        if (n == piece || !owns(r, n) || seen_[static_cast<std::size_t>(n)] == stamp_) continue;
        seen_[static_cast<std::size_t>(n)] = stamp_;
        ++reached;
        stack.push_back(n);
      }
    }
    return reached + 1 == owned.size();
  }

  struct Candidate {
    double later = 0.0;  ///< the later finish of the two after the move
    int piece = 0;
    int to = 0;
    bool operator<(const Candidate& o) const {
      return later != o.later ? later < o.later : std::pair(piece, to) < std::pair(o.piece, o.to);
    }
  };

  /// Moves that make the later of the latest robot and a neighbour finish
  /// sooner than the latest does now, best first.
  std::vector<Candidate> candidates(int latest) const {
    std::vector<Candidate> out;
    const double now = time_of(latest);
    const int cells = cells_[static_cast<std::size_t>(latest)];
    const int runs = runs_[static_cast<std::size_t>(latest)];
    for (const int piece : owned_[static_cast<std::size_t>(latest)]) {
      if (piece == start_piece_[static_cast<std::size_t>(latest)]) continue;
      const int size = pieces_[static_cast<std::size_t>(piece)].size();
      const double giver = time_of(latest, cells - size, runs + runs_change(latest, piece, -1));
      std::set<int> receivers;
      for (const int n : neighbours_[static_cast<std::size_t>(piece)]) {
        const int to = owner_[static_cast<std::size_t>(n)];
        if (to == latest || !receivers.insert(to).second) continue;
        const double taker = time_of(to, cells_[static_cast<std::size_t>(to)] + size,
                                     runs_[static_cast<std::size_t>(to)] + runs_change(to, piece, +1));
        const double later = std::max(giver, taker);
        if (later < now - 1e-9) out.push_back({later, piece, to});
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  int latest_robot() const {
    int latest = 0;
    for (int r = 1; r < problem_.robot_count(); ++r) {
      if (time_of(r) > time_of(latest)) latest = r;
    }
    return latest;
  }

  bool move_to_neighbour(int latest) {
    for (const Candidate& c : candidates(latest)) {
      if (!connected_without(latest, c.piece)) continue;
      give(latest, c.piece);
      take(c.to, c.piece);
      return true;
    }
    return false;
  }

  /// Robots whose shares touch each robot's.
  std::vector<std::set<int>> robot_neighbours() const {
    std::vector<std::set<int>> out(static_cast<std::size_t>(problem_.robot_count()));
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      for (const int n : neighbours_[p]) {
        const int a = owner_[p];
        const int b = owner_[static_cast<std::size_t>(n)];
        if (a != b) out[static_cast<std::size_t>(a)].insert(b);
      }
    }
    return out;
  }

  /// The piece `from` would best hand `to`: next to `to`'s share, not
  /// `from`'s start, leaving `from` connected; fewest runs left to `from`,
  /// then the smallest. -1 when none.
  int piece_to_hand(int from, int to) {
    int best = -1;
    std::tuple<int, int, int> best_rank{};
    for (const int piece : owned_[static_cast<std::size_t>(from)]) {
      if (piece == start_piece_[static_cast<std::size_t>(from)]) continue;
      const auto& around = neighbours_[static_cast<std::size_t>(piece)];
      if (std::none_of(around.begin(), around.end(), [&](int n) { return owns(to, n); })) continue;
      const std::tuple<int, int, int> ranked{runs_change(from, piece, -1) + runs_change(to, piece, +1),
                                             pieces_[static_cast<std::size_t>(piece)].size(), piece};
      if (best >= 0 && !(ranked < best_rank)) continue;
      if (!connected_without(from, piece)) continue;
      best = piece;
      best_rank = ranked;
    }
    return best;
  }

  /// Hands a piece along each link of `chain` (robots, each next to the
  /// one after); undone unless the first then finishes sooner and every
  /// other one sooner than the first did or no later than before.
  bool hand_along(const std::vector<int>& chain) {
    const double now = time_of(chain.front());
    std::vector<double> before;
    before.reserve(chain.size());
    for (const int r : chain) before.push_back(time_of(r));
    std::vector<std::tuple<int, int, int>> done;  // piece, from, to
    bool ok = true;
    for (std::size_t k = 0; k + 1 < chain.size() && ok; ++k) {
      const int piece = piece_to_hand(chain[k], chain[k + 1]);
      if (piece < 0) {
        ok = false;
        break;
      }
      give(chain[k], piece);
      take(chain[k + 1], piece);
      done.emplace_back(piece, chain[k], chain[k + 1]);
    }
    // The first finishes sooner, no other later than the first did or
    // later than it did itself: the robots that finish last get fewer.
    for (std::size_t k = 0; k < chain.size() && ok; ++k) {
      const double after = time_of(chain[k]);
      ok = after < now - 1e-9 || (k > 0 && after <= before[k] + 1e-9);
    }
    if (ok) return true;
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      const auto [piece, from, to] = *it;
      give(to, piece);
      take(from, piece);
    }
    return false;
  }

  /// When no neighbour of the latest robot can take a piece, pieces move
  /// along a chain of neighbouring shares to one that finishes sooner by a
  /// piece, each robot on it giving one piece and taking one. Chains
  /// through robots with room for two more turns on their way are tried
  /// first (one that finishes nearly as late as the latest would finish
  /// later with a lane more), then any; short chains first, as a long one
  /// breaks more lanes and fails more often.
  bool move_along_chain(int latest) {
    const std::vector<std::set<int>> around = robot_neighbours();
    const double now = time_of(latest);
    const double piece = static_cast<double>(cells_[static_cast<std::size_t>(latest)]) /
                         static_cast<double>(owned_[static_cast<std::size_t>(latest)].size());
    for (const bool roomy : {true, false}) {
      const auto passable = [&](int r) {
        return !roomy || time_of(r) + 4.0 * params_.turn_cost / speed(r) + piece / speed(r) < now;
      };
      if (try_chains(latest, around, now, piece, passable)) return true;
    }
    return false;
  }

  template <typename Passable>
  bool try_chains(int latest, const std::vector<std::set<int>>& around, double now, double piece,
                  Passable passable) {
    std::vector<int> parent(static_cast<std::size_t>(problem_.robot_count()), -2);
    std::vector<int> order{latest};
    parent[static_cast<std::size_t>(latest)] = -1;
    for (std::size_t head = 0; head < order.size(); ++head) {
      const int at = order[head];
      if (head > 0 && !passable(at)) continue;  // an end, not a way through
      for (const int n : around[static_cast<std::size_t>(at)]) {
        if (parent[static_cast<std::size_t>(n)] != -2) continue;
        parent[static_cast<std::size_t>(n)] = at;
        order.push_back(n);
      }
    }
    std::vector<int> ends;
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (time_of(order[k]) + piece < now) ends.push_back(order[k]);
    }
    constexpr std::size_t kChainsTried = 12;
    for (std::size_t k = 0; k < ends.size() && k < kChainsTried; ++k) {
      std::vector<int> chain;
      for (int r = ends[k]; r >= 0; r = parent[static_cast<std::size_t>(r)]) chain.push_back(r);
      std::reverse(chain.begin(), chain.end());
      if (chain.size() > 2 && hand_along(chain)) return true;
    }
    return false;
  }

  void balance(const Deadline& deadline) {
    // A round moves one piece, or one along each link of a chain: a few
    // dozen a robot balance the shares; the cap keeps large maps, where a
    // chain's search passes over every piece, within seconds.
    const auto robots = static_cast<std::size_t>(problem_.robot_count());
    const std::size_t budget = std::min(4 * pieces_.size(), 64 * robots) + 64;
    for (std::size_t round = 0; round < budget && !deadline.passed(); ++round) {
      const int latest = latest_robot();
      if (!move_to_neighbour(latest) && !move_along_chain(latest)) return;
    }
  }

  const Problem& problem_;
  ShareParams params_;
  std::vector<Piece> pieces_;
  std::vector<int> piece_of_;  ///< per grid cell, -1 for cells outside every lane
  std::vector<std::vector<int>> neighbours_;
  std::vector<int> start_piece_;
  std::vector<int> owner_;  ///< per piece
  std::vector<int> cells_;  ///< per robot
  std::vector<int> runs_;   ///< per robot
  std::vector<std::set<int>> owned_;
  std::vector<std::set<int>> frontier_;
  std::vector<unsigned> seen_;  ///< per piece, stamp_ where the last search went
  unsigned stamp_ = 0;
};

}  // namespace

Partition share_lanes(const Problem& problem, const Decomposition& decomposition, const ShareParams& params,
                      const Deadline& deadline) {
  return Sharing(problem, decomposition, params).run(deadline);
}

}  // namespace gridsweep::lanes
