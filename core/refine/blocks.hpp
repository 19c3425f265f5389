#pragma once

#include <array>

#include "core/grid.hpp"

namespace gridsweep::refine_detail {

/// The block alignment of a search whose moves hand over single cells.
inline constexpr int kSingleCells = -1;

/// The free cells of one 2x2 block.
struct Block {
  std::array<int, 4> cells{};
  int count = 0;
};

/// The alignment (2 * row parity + column parity of the blocks' top-left
/// cells) with the most 2x2 blocks of free cells.
int best_block_parity(const Grid& grid);

/// The block of alignment `parity` that holds cell i.
Block block_of(const Grid& grid, int i, int parity);

}  // namespace gridsweep::refine_detail
