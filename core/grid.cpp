#include "core/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace gridsweep {

std::string to_string(Cell cell) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + str.
  std::string out = "[";
  out.append(std::to_string(cell.row)).append(", ").append(std::to_string(cell.col)).append("]");
  return out;
}

Grid::Grid(int rows, int cols, std::vector<bool> blocked)
    : rows_(rows), cols_(cols), blocked_(std::move(blocked)) {
  if (rows < 1 || cols < 1) {
    throw std::invalid_argument("grid must be at least 1x1, got " + std::to_string(rows) + "x" +
                                std::to_string(cols));
  }
  if (blocked_.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
    throw std::invalid_argument("grid of " + std::to_string(rows) + "x" + std::to_string(cols) + " needs " +
                                std::to_string(rows * cols) + " cells, got " +
                                std::to_string(blocked_.size()));
  }
  free_count_ = static_cast<int>(std::count(blocked_.begin(), blocked_.end(), false));
  // Bytes first: reading vector<bool> bits four times a cell costs more
  // than the masks themselves.
  const std::vector<unsigned char> is_blocked(blocked_.begin(), blocked_.end());
  free_mask_.assign(blocked_.size(), 0);
  const auto width = static_cast<std::size_t>(cols_);
  std::size_t i = 0;
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col, ++i) {
      // Bits in kSteps order: up, right, down, left.
      const unsigned mask = (row > 0 && is_blocked[i - width] == 0 ? 1U : 0U) |
                            (col + 1 < cols_ && is_blocked[i + 1] == 0 ? 2U : 0U) |
                            (row + 1 < rows_ && is_blocked[i + width] == 0 ? 4U : 0U) |
                            (col > 0 && is_blocked[i - 1] == 0 ? 8U : 0U);
      free_mask_[i] = static_cast<std::uint8_t>(mask);
    }
  }
}

Grid Grid::from_ascii(const std::vector<std::string>& lines) {
  if (lines.empty()) throw std::invalid_argument("grid needs at least one row");
  const auto cols = lines.front().size();
  std::vector<bool> blocked;
  blocked.reserve(lines.size() * cols);
  for (std::size_t r = 0; r < lines.size(); ++r) {
    if (lines[r].size() != cols) {
      throw std::invalid_argument("row " + std::to_string(r) + " has " + std::to_string(lines[r].size()) +
                                  " cells, expected " + std::to_string(cols));
    }
    for (char ch : lines[r]) {
      if (ch != '.' && ch != '#') {
        throw std::invalid_argument(std::string("unexpected character '") + ch + "' in row " +
                                    std::to_string(r));
      }
      blocked.push_back(ch == '#');
    }
  }
  return Grid(static_cast<int>(lines.size()), static_cast<int>(cols), std::move(blocked));
}

Grid Grid::with_blocked(const std::vector<int>& cells) const {
  std::vector<bool> blocked = blocked_;
  for (int i : cells) blocked[static_cast<std::size_t>(i)] = true;
  return Grid(rows_, cols_, std::move(blocked));
}

}  // namespace gridsweep
