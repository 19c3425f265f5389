#include "core/refine/straighten.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <vector>

#include "core/refine/local_area.hpp"

namespace gridsweep::refine_detail {

namespace {

/// Positions first..last of the path as it is, walked backwards when
/// first > last. A rewired path is a few of these laid end to end.
struct Piece {
  int first = 0;
  int last = 0;
  int size() const { return std::abs(last - first) + 1; }
  int at(int offset) const { return first <= last ? first + offset : first - offset; }
};

constexpr int kMaxPieces = 5;
/// Entries of the facing lists a loop's scan may skip at once.
constexpr std::size_t kBlock = 16;

struct Rewiring {
  std::array<Piece, kMaxPieces> pieces{};
  int count = 0;
  void add(int first, int last) { pieces[static_cast<std::size_t>(count++)] = Piece{first, last}; }
};

/// Two steps of the path across a 2x2 square from each other: step lo
/// (cells lo -> lo + 1) and step hi, lo < hi; `same_way` when they run in
/// the same direction.
struct FacingSteps {
  int lo = 0;
  int hi = 0;
  bool same_way = false;
};

class Straightener {
 public:
  explicit Straightener(std::vector<Cell>& cells) : cells_(cells) {}

  StraightenStats run(std::int64_t max_evaluations) {
    StraightenStats stats;
    reindex();
    const int before = turns_;
    // Round the facing pairs, first improvement, until a whole round
    // keeps nothing: a kept rewiring renumbers the path, so the round
    // goes on from the same place in the new list.
    std::size_t at = 0;
    std::size_t idle = 0;
    while (idle < facing_.size() && evaluations_ < max_evaluations) {
      if (at >= facing_.size()) at = 0;
      if (improve_at(facing_[at])) {
        ++stats.moves;
        reindex();
        idle = 0;
      } else {
        ++at;
        ++idle;
      }
    }
    stats.turns_removed = before - turns_;
    stats.evaluations = evaluations_;
    return stats;
  }

 private:
  int n() const { return static_cast<int>(cells_.size()); }

  /// Positions of every cell, the turn at every position and its prefix
  /// sums, and the facing steps.
  void reindex() {
    if (first_position_.empty()) count_visits();
    // A rewiring keeps every cell's number of visits, so only where they
    // fall changes.
    fill_.assign(first_position_.begin(), first_position_.end() - 1);
    for (int k = 0; k < n(); ++k) {
      const int c = local(cell(k));
      local_at_[static_cast<std::size_t>(k)] = c;
      positions_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(c)]++)] = k;
    }
    turns_before_.assign(cells_.size() + 1, 0);
    for (int k = 0; k < n(); ++k) {
      turns_before_[static_cast<std::size_t>(k) + 1] =
          turns_before_[static_cast<std::size_t>(k)] + turn_of(k);
    }
    turns_ = turns_before_.back();
    find_facing();
  }

  /// The path's bounding box with a margin of one cell (so that every
  /// neighbour of a path cell has a local index), and where each cell's
  /// positions go in positions_.
  void count_visits() {
    row0_ = col0_ = 1 << 30;
    int row1 = -(1 << 30);
    int col1 = -(1 << 30);
    for (const Cell c : cells_) {
      row0_ = std::min(row0_, c.row);
      col0_ = std::min(col0_, c.col);
      row1 = std::max(row1, c.row);
      col1 = std::max(col1, c.col);
    }
    --row0_;
    --col0_;
    width_ = col1 - col0_ + 2;
    height_ = row1 - row0_ + 2;
    first_position_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) + 1, 0);
    for (const Cell c : cells_) ++first_position_[static_cast<std::size_t>(local(c)) + 1];
    for (std::size_t i = 1; i < first_position_.size(); ++i) first_position_[i] += first_position_[i - 1];
    positions_.assign(cells_.size(), 0);
    local_at_.assign(cells_.size(), 0);
  }

  int turn_of(int k) const {
    if (k <= 0 || k >= n() - 1) return 0;
    return turn_at(local_at(k - 1), local_at(k), local_at(k + 1));
  }

  Cell cell(int k) const { return cells_[static_cast<std::size_t>(k)]; }
  int local_at(int k) const { return local_at_[static_cast<std::size_t>(k)]; }
  /// Whether the cells at positions j and k are next to each other (in
  /// the box with its margin, a step of 1 never wraps round a row).
  bool adjacent(int j, int k) const {
    const int apart = std::abs(local_at(j) - local_at(k));
    return apart == 1 || apart == width_;
  }
  const FacingSteps& facing(int g) const { return facing_[static_cast<std::size_t>(g)]; }

  int local(Cell c) const { return (c.row - row0_) * width_ + (c.col - col0_); }

  /// Calls f(k) for every position k of the cell with local index i (a
  /// path cell or a neighbour of one).
  template <typename F>
  void for_positions(int i, F&& f) const {
    const auto from = static_cast<std::size_t>(i);
    for (int p = first_position_[from]; p < first_position_[from + 1]; ++p)
      f(positions_[static_cast<std::size_t>(p)]);
  }

  void find_facing() {
    facing_.clear();
    for (int k = 0; k + 1 < n(); ++k) {
      const int a = local_at(k);
      const int b = local_at(k + 1);
      // Perpendicular to the step (row, col) = (dr, dc): (dc, dr).
      const int side = b - a == 1 || a - b == 1 ? (b - a) * width_ : (b - a) / width_;
      for (const int sign : {1, -1}) {
        const int a2 = a + sign * side;
        const int b2 = b + sign * side;
        for_positions(a2, [&](int m) {
          if (m > k && m + 1 < n() && local_at(m + 1) == b2) facing_.push_back({k, m, true});
        });
        for_positions(b2, [&](int m) {
          if (m > k && m + 1 < n() && local_at(m + 1) == a2) facing_.push_back({k, m, false});
        });
      }
    }
    // facing_ comes out sorted by lo; by_hi_ is a counting sort by hi.
    hi_starts_.assign(cells_.size() + 1, 0);
    for (const FacingSteps& g : facing_) ++hi_starts_[static_cast<std::size_t>(g.hi) + 1];
    for (std::size_t k = 1; k < hi_starts_.size(); ++k) hi_starts_[k] += hi_starts_[k - 1];
    by_hi_.resize(facing_.size());
    for (std::size_t g = 0; g < facing_.size(); ++g) {
      by_hi_[static_cast<std::size_t>(hi_starts_[static_cast<std::size_t>(facing_[g].hi)]++)] =
          static_cast<int>(g);
    }
    // Per block of kBlock entries, the highest hi of facing_ and the lowest
    // lo of by_hi_: most facing steps are near each other, so a long loop
    // holds whole blocks of pairs with both steps inside it.
    const std::size_t blocks = (facing_.size() + kBlock - 1) / kBlock;
    block_highest_hi_.assign(blocks, -1);
    block_lowest_lo_.assign(blocks, n());
    for (std::size_t g = 0; g < facing_.size(); ++g) {
      int& highest = block_highest_hi_[g / kBlock];
      highest = std::max(highest, facing_[g].hi);
      int& lowest = block_lowest_lo_[g / kBlock];
      lowest = std::min(lowest, facing(by_hi_[g]).lo);
    }
  }

  /// Turns of the path the pieces make: those inside each piece, which a
  /// piece walked backwards keeps, and those at each piece's first and last
  /// cell, read off the few cells around them.
  int turns_of(const Rewiring& w) const {
    struct Near {
      int local;  ///< the cell's local index
      bool end_of_piece;
    };
    std::array<Near, 4 * kMaxPieces> near{};  // the first and last two cells of each piece
    std::size_t count = 0;
    int total = 0;
    for (int p = 0; p < w.count; ++p) {
      const Piece& piece = w.pieces[static_cast<std::size_t>(p)];
      const int size = piece.size();
      const int lo = std::min(piece.first, piece.last);
      const int hi = std::max(piece.first, piece.last);
      if (size >= 3)
        total +=
            turns_before_[static_cast<std::size_t>(hi)] - turns_before_[static_cast<std::size_t>(lo) + 1];
      // The first and last two cells; a gap between them stands for the
      // rest, whose turns are counted above.
      for (int q = 0; q < size; ++q) {
        if (q == 2 && size > 4) q = size - 2;
        near[count++] = Near{local_at(piece.at(q)), q == 0 || q == size - 1};
      }
    }
    for (std::size_t q = 1; q + 1 < count; ++q) {
      if (near[q].end_of_piece) total += turn_at(near[q - 1].local, near[q].local, near[q + 1].local);
    }
    return total;
  }

  /// Tries the rewirings at one pair of facing steps; keeps the one that
  /// turns least when it turns less than the path.
  bool improve_at(const FacingSteps& f) {
    Rewiring best;
    int best_turns = turns_;
    // `floor`: no fewer turns than this can come of w (skipped when that
    // is no better than the best so far).
    const auto consider = [&](const Rewiring& w, int floor) {
      ++evaluations_;
      if (floor >= best_turns) return;
      const int t = turns_of(w);
      if (t < best_turns) {
        best_turns = t;
        best = w;
      }
    };
    if (f.same_way) {
      Rewiring w;
      w.add(0, f.lo);
      w.add(f.hi, f.lo + 1);
      w.add(f.hi + 1, n() - 1);
      consider(w, 0);
    } else {
      relay_loop(f.lo, f.hi, consider);
    }
    if (best_turns >= turns_) return false;
    apply(best);
    return true;
  }

  /// The loop of positions i + 1 .. j (its ends are next to each other)
  /// cut out, the path closed over the gap, and the loop laid back in at
  /// every square where one of its steps faces one of the path's, or after
  /// the path's last cell.
  template <typename F>
  void relay_loop(int i, int j, F&& consider) {
    // Laying the loop in changes turns only where it goes in: at most
    // those of the two cells on either side go, so the path and the loop
    // apart bound every rewiring from below.
    Rewiring cut;
    cut.add(0, i);
    cut.add(j + 1, n() - 1);
    const int apart = turns_of(cut) + loop_turns(i, j);
    const auto path_turn = [&](int k) { return k == i || k == j + 1 ? 2 : turn_of(k); };
    const auto loop_turn = [&](int k) { return k == i + 1 || k == j ? 2 : turn_of(k); };
    // Facing steps one inside the loop and one outside: either the lower
    // lies inside (facing_ is sorted by lo) or the higher does (by_hi_).
    const auto lay_in = [&](int loop_step, int path_step) {
      Rewiring w;
      const bool from_m = adjacent(loop_step, path_step);
      if (path_step < i) {
        w.add(0, path_step);
        add_loop_between(w, i, j, loop_step, from_m);
        w.add(path_step + 1, i);
        w.add(j + 1, n() - 1);
      } else {
        w.add(0, i);
        w.add(j + 1, path_step);
        add_loop_between(w, i, j, loop_step, from_m);
        w.add(path_step + 1, n() - 1);
      }
      consider(w, apart - path_turn(path_step) - path_turn(path_step + 1) - loop_turn(loop_step) -
                      loop_turn(loop_step + 1));
    };
    const auto lo_inside = std::lower_bound(facing_.begin(), facing_.end(), i + 1,
                                            [](const FacingSteps& g, int step) { return g.lo < step; });
    for (auto g = static_cast<std::size_t>(lo_inside - facing_.begin());
         g < facing_.size() && facing_[g].lo < j;) {
      if (g % kBlock == 0 && block_highest_hi_[g / kBlock] <= j) {
        g += kBlock;
        continue;
      }
      if (facing_[g].hi > j) lay_in(facing_[g].lo, facing_[g].hi);
      ++g;
    }
    const auto hi_inside = std::lower_bound(by_hi_.begin(), by_hi_.end(), i + 1,
                                            [&](int g, int step) { return facing(g).hi < step; });
    for (auto g = static_cast<std::size_t>(hi_inside - by_hi_.begin());
         g < by_hi_.size() && facing(by_hi_[g]).hi < j;) {
      if (g % kBlock == 0 && block_lowest_lo_[g / kBlock] >= i) {
        g += kBlock;
        continue;
      }
      const FacingSteps& f = facing(by_hi_[g]);
      if (f.lo < i) lay_in(f.hi, f.lo);
      ++g;
    }
    // After the last cell, entered at any loop cell next to it, either way round.
    const int last = local_at(n() - 1);
    for (const int step : {-width_, 1, width_, -1}) {
      for_positions(last + step, [&](int m) {
        if (m <= i || m > j) return;
        Rewiring forward;
        forward.add(0, i);
        forward.add(j + 1, n() - 1);
        forward.add(m, j);
        if (m > i + 1) forward.add(i + 1, m - 1);
        const int floor = apart - path_turn(n() - 1) - 4;
        consider(forward, floor);
        Rewiring backward;
        backward.add(0, i);
        backward.add(j + 1, n() - 1);
        backward.add(m, i + 1);
        if (m < j) backward.add(j, m + 1);
        consider(backward, floor);
      });
    }
  }

  /// Turns of the loop i + 1 .. j closed over its ends.
  int loop_turns(int i, int j) const {
    const int b = local_at(i + 1);
    const int d = local_at(j);
    return turns_before_[static_cast<std::size_t>(j)] - turns_before_[static_cast<std::size_t>(i) + 2] +
           turn_at(d, b, local_at(i + 2)) + turn_at(local_at(j - 1), d, b);
  }

  /// The loop i + 1 .. j walked round from one end of its step m (cells m,
  /// m + 1) to the other: from m backwards when m comes first (`from_m`),
  /// else from m + 1 forwards.
  static void add_loop_between(Rewiring& w, int i, int j, int m, bool from_m) {
    if (from_m) {
      w.add(m, i + 1);
      w.add(j, m + 1);
    } else {
      w.add(m + 1, j);
      w.add(i + 1, m);
    }
  }

  void apply(const Rewiring& w) {
    std::vector<Cell> out;
    out.reserve(cells_.size());
    for (int p = 0; p < w.count; ++p) {
      const Piece& piece = w.pieces[static_cast<std::size_t>(p)];
      for (int q = 0; q < piece.size(); ++q) out.push_back(cell(piece.at(q)));
    }
    cells_ = std::move(out);
  }

  std::vector<Cell>& cells_;
  int row0_ = 0;
  int col0_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<int> first_position_;  ///< per local cell, into positions_
  std::vector<int> positions_;
  std::vector<int> local_at_;      ///< per position, its cell's local index
  std::vector<int> fill_;          ///< scratch for positions_
  std::vector<int> turns_before_;  ///< turns at positions 0 .. k-1
  int turns_ = 0;
  std::vector<FacingSteps> facing_;    ///< sorted by lo, then hi
  std::vector<int> by_hi_;             ///< indices into facing_, sorted by hi
  std::vector<int> hi_starts_;         ///< scratch for by_hi_
  std::vector<int> block_highest_hi_;  ///< per kBlock entries of facing_
  std::vector<int> block_lowest_lo_;   ///< per kBlock entries of by_hi_
  std::int64_t evaluations_ = 0;
};

}  // namespace

StraightenStats straighten(CoveragePath& path, std::int64_t max_evaluations) {
  if (path.cells.size() < 4) return {};
  return Straightener(path.cells).run(max_evaluations);
}

}  // namespace gridsweep::refine_detail
