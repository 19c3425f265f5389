#pragma once

#include <cstdint>
#include <string>

#include "core/problem.hpp"

namespace gridsweep::testing_support {

struct MapSpec {
  int rows = 20;
  int cols = 20;
  double obstacle_share = 0.2;
  int robots = 4;
  std::uint64_t seed = 1;
};

/// A seeded random map of rectangular obstacles (1x1 to 5x5); free cells
/// outside the largest connected region are blocked, so every free cell is
/// reachable; robots "r1", "r2", ... start on distinct random free cells.
Problem generated_problem(const MapSpec& spec);

/// The k-th of a family of specs for property tests: sizes from 1x9 to
/// 48x36, obstacle shares 0 to 0.45 and 1 to 64 robots, varied together,
/// seeded first_seed + k.
MapSpec varied_spec(int k, std::uint64_t first_seed);

/// A benchmark request of shared/bench as a core problem (cells maps only).
Problem bench_problem(const std::string& relative_path);

}  // namespace gridsweep::testing_support
