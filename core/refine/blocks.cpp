#include "core/refine/blocks.hpp"

#include <algorithm>

namespace gridsweep::refine_detail {

int best_block_parity(const Grid& grid) {
  std::array<int, 4> whole{};
  for (int r = 0; r + 1 < grid.rows(); ++r) {
    for (int c = 0; c + 1 < grid.cols(); ++c) {
      if (grid.is_free(Cell{r, c}) && grid.is_free(Cell{r, c + 1}) && grid.is_free(Cell{r + 1, c}) &&
          grid.is_free(Cell{r + 1, c + 1})) {
        ++whole[static_cast<std::size_t>((r % 2) * 2 + c % 2)];
      }
    }
  }
  return static_cast<int>(std::max_element(whole.begin(), whole.end()) - whole.begin());
}

Block block_of(const Grid& grid, int i, int parity) {
  const Cell c = grid.cell(i);
  const int r0 = c.row - ((c.row - parity / 2) % 2 + 2) % 2;
  const int c0 = c.col - ((c.col - parity % 2) % 2 + 2) % 2;
  Block out;
  for (int dr = 0; dr < 2; ++dr) {
    for (int dc = 0; dc < 2; ++dc) {
      const Cell x{r0 + dr, c0 + dc};
      if (grid.is_free(x)) out.cells[static_cast<std::size_t>(out.count++)] = grid.index(x);
    }
  }
  return out;
}

}  // namespace gridsweep::refine_detail
