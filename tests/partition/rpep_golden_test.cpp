// RPEP's partitions pinned on seeded maps: its speedups (core/partition/README.md)
// must never change which robot owns which cell, and a change that should
// is then a visible diff of tests/partition/rpep_partitions.golden.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/partition/rpep.hpp"
#include "partition_checks.hpp"
#include "tests/support/golden_files.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep {
namespace {

namespace fs = std::filesystem;

const fs::path kGolden = fs::path(GRIDSWEEP_PARTITION_TESTS_DIR) / "rpep_partitions.golden";

/// A larger map than random_problem's (which stay below 36x36): on these
/// the redistribution's scan budget, not balance, is what stops it.
Problem large_problem(std::uint64_t seed, int side, int robot_count) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng); };
  std::vector<bool> blocked(static_cast<std::size_t>(side * side), false);
  for (int k = 0; k < side * side / 60; ++k) {
    const int top = uniform(0, side - 1);
    const int left = uniform(0, side - 1);
    for (int r = top; r < std::min(side, top + uniform(1, 6)); ++r) {
      for (int c = left; c < std::min(side, left + uniform(1, 6)); ++c)
        blocked[static_cast<std::size_t>(r * side + c)] = true;
    }
  }
  const Grid rough(side, side, std::move(blocked));
  Grid grid = testing_support::only_region(rough, testing_support::largest_free_region(rough));
  std::vector<int> free_cells;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (grid.is_free(cell)) free_cells.push_back(cell);
  }
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  std::vector<Robot> robots;
  for (int r = 0; r < robot_count; ++r)
    robots.push_back(
        Robot{testing_support::numbered_robot_id(r), grid.cell(free_cells[static_cast<std::size_t>(r)])});
  return Problem(std::move(grid), std::move(robots));
}

/// FNV-1a over the owners, as a fixed-width hex string.
std::string fingerprint(const Partition& partition) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (int owner : partition.owner) {
    hash ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(owner));
    hash *= 0x100000001b3ULL;
  }
  std::ostringstream out;
  out << std::hex << hash;
  return out.str();
}

std::string current_fingerprints() {
  std::ostringstream out;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Problem problem = testing_support::random_problem(seed);
    out << "random-" << seed << " " << fingerprint(partition_rpep(problem, RpepParams{}, Deadline{})) << "\n";
  }
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem problem = large_problem(seed, 128, 16);
    out << "large-128-" << seed << " " << fingerprint(partition_rpep(problem, RpepParams{}, Deadline{}))
        << "\n";
  }
  return out.str();
}

TEST(RpepGolden, PartitionsMatchTheCheckedInFingerprints) {
  const std::string now = current_fingerprints();
  if (testing_support::updating_golden()) {
    std::ofstream(kGolden, std::ios::binary) << now;
    GTEST_SKIP() << "wrote " << kGolden;
  }
  ASSERT_TRUE(fs::exists(kGolden)) << kGolden << " is missing; GRIDSWEEP_UPDATE_GOLDEN=1 writes it";
  EXPECT_EQ(testing_support::read_text(kGolden), now)
      << "RPEP now partitions some seeded map differently (GRIDSWEEP_UPDATE_GOLDEN=1 rewrites the file "
         "when that is meant)";
}

}  // namespace
}  // namespace gridsweep
