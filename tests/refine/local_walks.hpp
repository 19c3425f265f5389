#pragma once

#include <cstdint>
#include <vector>

#include "core/refine/local_area.hpp"

namespace gridsweep::testing_support {

/// The largest region of a random grid with about `blocked` percent
/// obstacles, as a local area from its first cell.
refine_detail::LocalArea random_local_area(std::uint64_t seed, int rows, int cols, int blocked);

/// A poor covering walk to start from: the breadth-first order of the
/// cells, each reached from the last by a shortest path.
std::vector<int> breadth_first_walk(const refine_detail::LocalArea& area);

}  // namespace gridsweep::testing_support
