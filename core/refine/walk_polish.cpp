#include "core/refine/walk_polish.hpp"

#include <algorithm>
#include <array>
#include <memory>

namespace gridsweep::refine_detail {

namespace {

/// A kick swaps two neighbouring stretches of at most this many cities, so
/// the descent after it repairs a small region instead of the whole tour;
/// wide enough that a kick escapes the local optima of corridors, where
/// narrower ones stay stuck (docs/decisions/0003-polish-kicks.md).
constexpr int kKickWindow = 50;
constexpr int kMaxSegment = 3;

/// A deterministic generator of its own, so walks do not depend on the
/// standard library's distributions.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  int below(int n) {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    z ^= z >> 31U;
    return static_cast<int>(z % static_cast<std::uint64_t>(n));
  }

 private:
  std::uint64_t state_;
};

/// A change of the tour and what it saves; delta < 0 shortens it.
struct TourMove {
  enum class Kind { kNone, kReverse, kShift };
  Kind kind = Kind::kNone;
  int delta = 0;
  int from = 0;  ///< kReverse: first position reversed; kShift: first of the segment
  int to = 0;    ///< kReverse: last position reversed; kShift: insert after this position
  int length = 0;
  bool reversed = false;
};

class WalkPolisher {
 public:
  WalkPolisher(const LocalArea& area, DistanceCache* tables)
      : area_(area), n_(static_cast<int>(area.cells.size())) {
    city_of_.assign(static_cast<std::size_t>(area.grid.size()), -1);
    for (int k = 0; k < n_; ++k)
      city_of_[static_cast<std::size_t>(area.cells[static_cast<std::size_t>(k)])] = k;
    table_ = distance_table(area, city_of_, tables);
    dist_ = table_->dist.data();
    near_ = table_->near.data();
  }

  /// Whether every cell can reach every other (the distance table says).
  bool connected() const { return table_->connected(); }

  /// The order of first visits of `cells` (local indices; those not in the
  /// area are skipped), the start first; cities it misses are inserted where
  /// they lengthen the tour least. False when it misses any and
  /// `insert_missing` is false.
  bool take(const std::vector<int>& cells, bool insert_missing) {
    std::vector<char> seen(static_cast<std::size_t>(n_), 0);
    const int start = city_of_[static_cast<std::size_t>(area_.start)];
    order_.assign(1, start);
    seen[static_cast<std::size_t>(start)] = 1;
    for (int cell : cells) {
      const int c = city_of_[static_cast<std::size_t>(cell)];
      if (c < 0) {
        if (!insert_missing) return false;
        continue;
      }
      if (seen[static_cast<std::size_t>(c)] == 0) {
        seen[static_cast<std::size_t>(c)] = 1;
        order_.push_back(c);
      }
    }
    if (static_cast<int>(order_.size()) != n_ && !insert_missing) return false;
    for (int c = 0; c < n_; ++c) {
      if (seen[static_cast<std::size_t>(c)] == 0) insert_cheapest(c);
    }
    reindex();
    return true;
  }

  /// Improving moves around the links of the cities waiting to be looked
  /// at, until none is left (the "don't look" rule of 2-opt): a city waits
  /// again when one of its links changes or a link of a city near it does,
  /// since its moves pair it with those. After a kick only the region the
  /// kick touched needs a look, not the whole tour.
  void descend(int target) {
    while (!waiting_.empty()) {
      if (length() <= target) break;
      const int city = waiting_.back();
      waiting_.pop_back();
      waits_[static_cast<std::size_t>(city)] = 0;
      const int p = position(city);
      for (const int i : {p - 1, p}) {
        if (i < 0 || i + 1 >= n_ || link(i) <= 1) continue;
        // Neighbouring cities wake together and share a link: looked at
        // once while the tour stays as it is, it gains nothing again.
        if (unchanged_since_[static_cast<std::size_t>(i)] == tour_version_) continue;
        const TourMove move = best_move_at(i);
        unchanged_since_[static_cast<std::size_t>(i)] = tour_version_;
        if (move.delta < 0) {
          wake_ends_of(move);
          apply(move);
          wake(city);
          break;
        }
      }
    }
    for (const int city : waiting_) waits_[static_cast<std::size_t>(city)] = 0;
    waiting_.clear();
  }

  void wake(int city) {
    if (waits_[static_cast<std::size_t>(city)] != 0) return;
    waits_[static_cast<std::size_t>(city)] = 1;
    waiting_.push_back(city);
  }

  /// The city at a position and the cities near it.
  void wake_around(int position) {
    if (position < 0 || position >= n_) return;
    const int city = at(position);
    wake(city);
    for (int m = 0; m < kNearCities && near(city)[m] >= 0; ++m) wake(near(city)[m]);
  }

  /// The cities whose links the move replaces, and those near them.
  void wake_ends_of(const TourMove& m) {
    if (m.kind == TourMove::Kind::kReverse) {
      for (const int k : {m.from - 1, m.from, m.to, m.to + 1}) wake_around(k);
      return;
    }
    const int e = m.from + m.length - 1;
    for (const int k : {m.from - 1, m.from, e, e + 1, m.to, m.to + 1}) wake_around(k);
  }

  void search(const PolishEffort& effort) {
    waits_.assign(static_cast<std::size_t>(n_), 0);
    for (int k = n_ - 1; k >= 0; --k) wake(at(k));
    descend(effort.target_length);
    if (n_ < 4) return;
    SplitMix rng(effort.seed);
    std::vector<int> best = order_;
    int best_cost = cost_;
    int best_turns = turns();
    for (int kick = 0; kick < effort.kicks && length() > effort.target_length; ++kick) {
      // Kick and descent change one stretch of the tour; only it is copied
      // to keep or to undo them.
      touched_from_ = n_;
      touched_to_ = -1;
      double_bridge(rng);
      descend(effort.target_length);
      if (touched_to_ < touched_from_) continue;
      // Often the descent undoes the kick: nothing to keep or to undo.
      if (cost_ == best_cost && std::equal(order_.begin() + touched_from_, order_.begin() + touched_to_ + 1,
                                           best.begin() + touched_from_))
        continue;
      auto stretch = [&](const std::vector<int>& from, std::vector<int>& to) {
        std::copy(from.begin() + touched_from_, from.begin() + touched_to_ + 1, to.begin() + touched_from_);
      };
      // As short, it must turn no more: the search drifts along equal
      // lengths towards straighter walks.
      const int now_turns = cost_ <= best_cost ? turns() : 0;
      if (cost_ < best_cost || (cost_ == best_cost && now_turns <= best_turns)) {
        stretch(order_, best);
        best_cost = cost_;
        best_turns = now_turns;
      } else {
        stretch(best, order_);
        reindex(touched_from_, touched_to_);
        cost_ = best_cost;
      }
    }
  }

  int length() const { return cost_ + 1; }

  int turns() const { return walk_turns(walk()); }

  /// The order joined by shortest paths, each going straight on where it
  /// can, so the joins add few turns.
  std::vector<int> walk() const {
    std::vector<int> out{cell(order_[0])};
    out.reserve(static_cast<std::size_t>(length()));
    for (int k = 1; k < n_; ++k) {
      const int target = order_[static_cast<std::size_t>(k)];
      // A link of one step has one way (most links are such).
      if (link(k - 1) == 1) {
        out.push_back(cell(target));
        continue;
      }
      while (city_of_[static_cast<std::size_t>(out.back())] != target)
        out.push_back(step_towards(out, target));
    }
    return out;
  }

 private:
  int cell(int city) const { return area_.cells[static_cast<std::size_t>(city)]; }
  int d(int a, int b) const { return dist_[static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + b]; }
  int at(int position) const { return order_[static_cast<std::size_t>(position)]; }
  int position(int city) const { return pos_[static_cast<std::size_t>(city)]; }
  /// Kept per position, as the descent reads each link many times a move.
  int link(int i) const { return links_[static_cast<std::size_t>(i)]; }
  /// Distance from position i's city to position j's, 0 past the end (an
  /// open tour ends anywhere).
  int link_to(int i, int j) const { return j < n_ ? d(at(i), at(j)) : 0; }
  int link_or_end(int i) const { return i + 1 < n_ ? link(i) : 0; }

  void insert_cheapest(int city) {
    const int count = static_cast<int>(order_.size());
    int best_after = count - 1;
    int best_delta = d(order_.back(), city);
    for (int p = 0; p + 1 < count; ++p) {
      const int a = order_[static_cast<std::size_t>(p)];
      const int b = order_[static_cast<std::size_t>(p) + 1];
      const int delta = d(a, city) + d(city, b) - d(a, b);
      if (delta < best_delta) {
        best_delta = delta;
        best_after = p;
      }
    }
    order_.insert(order_.begin() + best_after + 1, city);
  }

  void reindex() {
    ++tour_version_;
    unchanged_since_.assign(static_cast<std::size_t>(n_), -1);
    pos_.resize(static_cast<std::size_t>(n_));
    links_.assign(static_cast<std::size_t>(n_), 0);
    cost_ = 0;
    for (int k = 0; k < n_; ++k) {
      pos_[static_cast<std::size_t>(at(k))] = k;
      if (k + 1 < n_) {
        links_[static_cast<std::size_t>(k)] = d(at(k), at(k + 1));
        cost_ += link(k);
      }
    }
  }

  /// After positions from..to changed: their cities' positions, and the
  /// links into and out of them.
  void reindex(int from, int to) {
    ++tour_version_;
    for (int k = from; k <= to; ++k) pos_[static_cast<std::size_t>(at(k))] = k;
    for (int k = std::max(from - 1, 0); k <= std::min(to, n_ - 2); ++k)
      links_[static_cast<std::size_t>(k)] = d(at(k), at(k + 1));
    touched_from_ = std::min(touched_from_, from);
    touched_to_ = std::max(touched_to_, to);
  }

  /// Reversing positions x..y (1 <= x < y), kept when it beats `best`.
  void try_reversal(TourMove& best, int x, int y) const {
    const int delta = d(at(x - 1), at(y)) + link_to(x, y + 1) - link(x - 1) - link_or_end(y);
    if (delta < best.delta) best = TourMove{TourMove::Kind::kReverse, delta, x, y, 0, false};
  }

  /// Positions s..e of the tour, to be moved elsewhere; what taking them
  /// out saves is the same wherever they go, so it is counted once.
  struct Stretch {
    int s, e, len, first, last, removed;
    int span;  ///< distance between its ends
  };
  Stretch stretch(int s, int len) const {
    const int e = s + len - 1;
    return {s, e, len, at(s), at(e), link(s - 1) + link_or_end(e) - link_to(s - 1, e + 1), d(at(s), at(e))};
  }

  /// Whether moving the stretch anywhere could beat `best`: its two new
  /// links with the one they replace form a detour round the stretch's
  /// ends (the triangle inequality), so no insertion adds less than -span.
  static bool can_gain(const Stretch& st, const TourMove& best) { return -st.span - st.removed < best.delta; }

  /// The stretch moved to after position k (outside it), either way round,
  /// each kept when it beats `best`.
  void try_shifts(TourMove& best, const Stretch& st, int k) const {
    const bool has_next = k + 1 < n_;
    // The cities at k and k + 1 lie outside the stretch, so each link to it
    // is a step at least: a move that cannot beat `best` is not looked at.
    if (std::max(has_next ? 2 - link(k) : 1, -st.span) - st.removed >= best.delta) return;
    const int u = at(k);
    const int v = has_next ? at(k + 1) : -1;
    const int kept = has_next ? -link(k) : 0;
    const int forward = d(u, st.first) + (has_next ? d(st.last, v) : 0) + kept - st.removed;
    if (forward < best.delta) best = TourMove{TourMove::Kind::kShift, forward, st.s, k, st.len, false};
    const int backward = d(u, st.last) + (has_next ? d(st.first, v) : 0) + kept - st.removed;
    if (backward < best.delta) best = TourMove{TourMove::Kind::kShift, backward, st.s, k, st.len, true};
  }

  /// Positions s..s+len-1 moved into the gap after position i (outside
  /// them). Before the stretch is measured: the two links into the gap are
  /// a step each at least, and taking the stretch out saves at most its own
  /// two links less the one step that closes the tour again.
  void try_into_gap(TourMove& best, int i, int s, int len) const {
    const int e = s + len - 1;
    if (s < 1 || e >= n_ || (s <= i + 1 && e >= i)) return;
    const int most_removed = link(s - 1) + link_or_end(e) - (e + 1 < n_ ? 1 : 0);
    if (2 - link(i) - most_removed >= best.delta) return;
    try_shifts(best, stretch(s, len), i);
  }

  void shifts_next_to(TourMove& best, const Stretch& st, int city) const {
    const int k = position(city);
    for (const int after : {k, k - 1}) {
      if (after < 0 || (after >= st.s - 1 && after <= st.e)) continue;
      try_shifts(best, st, after);
    }
  }

  const int* near(int city) const { return near_ + static_cast<std::size_t>(city) * kNearCities; }

  /// The best 2-opt or Or-opt move that removes the link from position i
  /// to i + 1, with partners among the near cities of its two ends.
  TourMove best_move_at(int i) const {
    TourMove best;
    const int a = at(i);
    const int b = at(i + 1);
    for (int m = 0; m < kNearCities && near(a)[m] >= 0; ++m) {
      const int j = position(near(a)[m]);
      if (j > i + 1) try_reversal(best, i + 1, j);
      if (j + 1 < i) try_reversal(best, j + 1, i);
    }
    for (int m = 0; m < kNearCities && near(b)[m] >= 0; ++m) {
      const int j = position(near(b)[m]);
      if (j >= 1 && j < i) try_reversal(best, j, i);
      if (j > i + 2) try_reversal(best, i + 1, j - 1);
    }
    for (int len = 1; len <= kMaxSegment; ++len) {
      // The stretch after the link, and the one before it, moved elsewhere.
      if (i + len < n_) {
        const Stretch after_link = stretch(i + 1, len);
        if (can_gain(after_link, best)) {
          for (int m = 0; m < kNearCities && near(b)[m] >= 0; ++m)
            shifts_next_to(best, after_link, near(b)[m]);
          // A stretch of one city ends at b: its near cities were just tried.
          for (int m = 0; len > 1 && m < kNearCities && near(at(i + len))[m] >= 0; ++m)
            shifts_next_to(best, after_link, near(at(i + len))[m]);
        }
      }
      if (i - len + 1 >= 1) {
        const Stretch before_link = stretch(i - len + 1, len);
        if (can_gain(before_link, best)) {
          for (int m = 0; m < kNearCities && near(a)[m] >= 0; ++m)
            shifts_next_to(best, before_link, near(a)[m]);
        }
      }
      // A stretch near a moved into the gap: from the near city on, or up
      // to it (one and the same stretch when it is one city long).
      for (int m = 0; m < kNearCities && near(a)[m] >= 0; ++m) {
        const int j = position(near(a)[m]);
        try_into_gap(best, i, j, len);
        if (len > 1) try_into_gap(best, i, j - len + 1, len);
      }
    }
    return best;
  }

  void apply(const TourMove& m) {
    cost_ += m.delta;
    auto begin = order_.begin();
    if (m.kind == TourMove::Kind::kReverse) {
      std::reverse(begin + m.from, begin + m.to + 1);
      reindex(m.from, m.to);
      return;
    }
    const int s = m.from;
    const int e = s + m.length - 1;
    if (m.to > e) {
      std::rotate(begin + s, begin + e + 1, begin + m.to + 1);
      if (m.reversed) std::reverse(begin + m.to - m.length + 1, begin + m.to + 1);
      reindex(s, m.to);
    } else {
      std::rotate(begin + m.to + 1, begin + s, begin + e + 1);
      if (m.reversed) std::reverse(begin + m.to + 1, begin + m.to + 1 + m.length);
      reindex(m.to + 1, e);
    }
  }

  /// Swaps two neighbouring stretches of the tour (the double bridge, kept
  /// local), which 2-opt and Or-opt cannot undo in one move.
  void double_bridge(SplitMix& rng) {
    const int p1 = 1 + rng.below(n_ - 2);
    const int p2 = std::min(n_ - 1, p1 + 1 + rng.below(kKickWindow));
    const int p3 = std::min(n_, p2 + 1 + rng.below(kKickWindow));
    if (p2 >= p3) return;
    const int before = link(p1 - 1) + link(p2 - 1) + link_or_end(p3 - 1);
    std::rotate(order_.begin() + p1, order_.begin() + p2, order_.begin() + p3);
    const int middle = p1 + p3 - p2;
    reindex(p1, p3 - 1);
    cost_ += link(p1 - 1) + link(middle - 1) + link_or_end(p3 - 1) - before;
    for (const int k : {p1 - 1, p1, middle - 1, middle, p3 - 1, p3}) wake_around(k);
  }

  int step_towards(const std::vector<int>& walk, int target) const {
    const int here = walk.back();
    const int heading = walk.size() >= 2 ? here - walk[walk.size() - 2] : 0;
    const int remaining = d(city_of_[static_cast<std::size_t>(here)], target);
    std::array<int, 4> next{};
    const int count = area_.grid.free_neighbours(here, next);
    int chosen = -1;
    for (int k = 0; k < count; ++k) {
      const int j = next[static_cast<std::size_t>(k)];
      const int city = city_of_[static_cast<std::size_t>(j)];
      if (city < 0 || d(city, target) != remaining - 1) continue;
      if (chosen < 0 || j - here == heading) chosen = j;
    }
    return chosen;
  }

  const LocalArea& area_;
  int n_;
  std::vector<int> city_of_;
  std::shared_ptr<const DistanceTable> table_;
  const std::uint16_t* dist_ = nullptr;  ///< table_'s distances
  const int* near_ = nullptr;            ///< table_'s nearest cities
  std::vector<int> order_;
  std::vector<int> pos_;
  std::vector<int> links_;    ///< links_[k]: distance from position k's city to k + 1's
  std::vector<int> waiting_;  ///< cities whose links the descent looks at next
  std::vector<char> waits_;
  int touched_from_ = 0;  ///< the stretch of positions changed since the last kick began
  int touched_to_ = -1;
  int cost_ = 0;
  /// Changes of the tour so far, and per link position the count at which
  /// best_move_at last found nothing there.
  long long tour_version_ = 0;
  std::vector<long long> unchanged_since_;
};

}  // namespace

std::vector<int> polish_walk(const LocalArea& area, const std::vector<int>& walk, const PolishEffort& effort,
                             DistanceCache* tables) {
  const int n = static_cast<int>(area.cells.size());
  if (n < 3 || n > kMaxPolishCells || walk.empty() || walk.front() != area.start) return walk;
  WalkPolisher polisher(area, tables);
  if (!polisher.connected() || !polisher.take(walk, false)) return walk;
  polisher.search(effort);
  if (polisher.length() >= static_cast<int>(walk.size())) return walk;
  return polisher.walk();
}

std::vector<int> repair_walk(const LocalArea& area, const std::vector<int>& cells_in_order,
                             const PolishEffort& effort, DistanceCache* tables) {
  const int n = static_cast<int>(area.cells.size());
  if (n > kMaxPolishCells) return {};
  if (n == 1) return {area.start};
  WalkPolisher polisher(area, tables);
  if (!polisher.connected()) return {};
  polisher.take(cells_in_order, true);
  polisher.search(effort);
  return polisher.walk();
}

}  // namespace gridsweep::refine_detail
