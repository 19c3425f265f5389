#pragma once

#include <cstdint>

#include "core/coverage/coverage_path.hpp"

namespace gridsweep::refine_detail {

/// What straighten did.
struct StraightenStats {
  int moves = 0;                 ///< rewirings kept, each with fewer turns
  int turns_removed = 0;         ///< turns before minus turns after
  std::int64_t evaluations = 0;  ///< rewirings weighed
};

/// Rewires a path where two of its steps face each other across a 2x2
/// square of cells, which changes its turns but neither its length nor the
/// cells it visits: a reversal of the stretch between two steps that run
/// the same way (2-opt), or, for two steps that run opposite ways, the
/// loop between them cut off (its ends are next to each other) and laid
/// back in at another such square or at the path's end. Only rewirings
/// that turn less are kept, until none is left or `max_evaluations`
/// rewirings have been weighed. The start stays first; same path, same
/// result.
StraightenStats straighten(CoveragePath& path, std::int64_t max_evaluations);

}  // namespace gridsweep::refine_detail
