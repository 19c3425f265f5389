#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gridsweep {

/// A cell of the grid, zero-based; row 0 is the top row.
struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
  friend auto operator<=>(const Cell&, const Cell&) = default;
};

std::string to_string(Cell cell);  // "[3, 7]", as clients write it

/// The four moves, in the fixed order every tie-break of ours uses.
inline constexpr std::array<Cell, 4> kSteps{{{-1, 0}, {0, 1}, {1, 0}, {0, -1}}};

/// An occupancy grid: each cell is free or an obstacle. Cells are also
/// addressed by a dense index (row * cols + col) so that algorithms can keep
/// per-cell state in flat vectors.
class Grid {
 public:
  /// Throws std::invalid_argument unless rows, cols >= 1 and
  /// blocked.size() == rows * cols.
  Grid(int rows, int cols, std::vector<bool> blocked);
  /// Parses rows of '.' (free) and '#' (obstacle); throws on anything else.
  static Grid from_ascii(const std::vector<std::string>& lines);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  int free_count() const { return free_count_; }

  bool contains(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }
  bool is_free(Cell c) const { return contains(c) && !blocked_[index(c)]; }
  bool is_free(int i) const { return !blocked_[static_cast<std::size_t>(i)]; }
  int index(Cell c) const { return c.row * cols_ + c.col; }
  Cell cell(int i) const { return {i / cols_, i % cols_}; }

  /// Bit k set when the neighbour kSteps[k] of cell index i is on the grid
  /// and free (whether i itself is free or not).
  std::uint8_t free_mask(int i) const { return free_mask_[static_cast<std::size_t>(i)]; }

  /// Free 4-neighbours of cell index i, in kSteps order; returns how many.
  /// Inline and read off a mask made once: it is the innermost step of
  /// every search, and a division and four bit reads per call showed.
  int free_neighbours(int i, std::array<int, 4>& out) const {
    const unsigned mask = free_mask_[static_cast<std::size_t>(i)];
    std::size_t n = 0;
    if ((mask & 1U) != 0) out[n++] = i - cols_;
    if ((mask & 2U) != 0) out[n++] = i + 1;
    if ((mask & 4U) != 0) out[n++] = i + cols_;
    if ((mask & 8U) != 0) out[n++] = i - 1;
    return static_cast<int>(n);
  }

  /// The same grid with the given cells blocked as well.
  Grid with_blocked(const std::vector<int>& cells) const;

 private:
  int rows_;
  int cols_;
  std::vector<bool> blocked_;
  /// Per cell, bit k set when the neighbour kSteps[k] is on the grid and free.
  std::vector<std::uint8_t> free_mask_;
  int free_count_ = 0;
};

}  // namespace gridsweep
