#pragma once

#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/grid.hpp"
#include "core/plan.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// Changes of direction along a path: 1 per 90-degree turn, 2 per reversal.
int count_turns(const CoveragePath& path);

/// max(ceil(to cover / robots), 1 + largest BFS distance from a cell to
/// cover to its nearest start), over the cells to cover reachable from some
/// start; distances run through every free cell.
int lower_bound(const Problem& problem);

/// Fills plan.robots and plan.metrics from plan.partition and plan.paths.
void compute_metrics(const Problem& problem, Plan& plan);

}  // namespace gridsweep
