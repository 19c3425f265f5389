#include "tests/support/generated_maps.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tests/support/map_regions.hpp"

namespace gridsweep::testing_support {

Problem generated_problem(const MapSpec& spec) {
  std::mt19937_64 rng(spec.seed);
  const int cells = spec.rows * spec.cols;
  std::vector<bool> blocked(static_cast<std::size_t>(cells), false);
  const int target = static_cast<int>(spec.obstacle_share * cells);
  std::uniform_int_distribution<int> size_of(1, 5);
  for (int placed = 0, tries = 0; placed < target && tries < 10 * cells; ++tries) {
    const int h = size_of(rng);
    const int w = size_of(rng);
    const int r0 = std::uniform_int_distribution<int>(0, spec.rows - 1)(rng);
    const int c0 = std::uniform_int_distribution<int>(0, spec.cols - 1)(rng);
    for (int r = r0; r < std::min(spec.rows, r0 + h); ++r) {
      for (int c = c0; c < std::min(spec.cols, c0 + w); ++c) {
        if (!blocked[static_cast<std::size_t>(r * spec.cols + c)] && placed < target) {
          blocked[static_cast<std::size_t>(r * spec.cols + c)] = true;
          ++placed;
        }
      }
    }
  }
  const Grid rough(spec.rows, spec.cols, std::move(blocked));
  Grid grid = only_region(rough, largest_free_region(rough));
  std::vector<int> free_cells;
  for (int i = 0; i < cells; ++i) {
    if (grid.is_free(i)) free_cells.push_back(i);
  }
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  const int n = std::min<int>(spec.robots, static_cast<int>(free_cells.size()));
  std::vector<Robot> robots;
  for (int r = 0; r < n; ++r) {
    const int i = free_cells[static_cast<std::size_t>(r)];
    robots.push_back({numbered_robot_id(r + 1), grid.cell(i)});
  }
  return Problem(std::move(grid), std::move(robots));
}

namespace {

/// Just enough JSON for the bench requests (cells maps and [row, col]
/// starts), so that core tests need no JSON library.
std::vector<std::string> quoted_strings_after(const std::string& text, const std::string& key) {
  std::vector<std::string> out;
  std::size_t at = text.find("\"" + key + "\"");
  if (at == std::string::npos) return out;
  at = text.find('[', at);
  const std::size_t end = text.find(']', at);
  for (std::size_t q = text.find('"', at); q < end; q = text.find('"', q + 1)) {
    const std::size_t close = text.find('"', q + 1);
    out.push_back(text.substr(q + 1, close - q - 1));
    q = close;
  }
  return out;
}

}  // namespace

Problem bench_problem(const std::string& relative_path) {
  std::ifstream file(std::string(GRIDSWEEP_SHARED_DIR) + "/bench/" + relative_path);
  if (!file) throw std::runtime_error("cannot open bench request " + relative_path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  const std::vector<std::string> lines = quoted_strings_after(text, "cells");
  std::vector<Robot> robots;
  for (std::size_t at = text.find("\"id\""); at != std::string::npos; at = text.find("\"id\"", at + 1)) {
    const std::size_t q1 = text.find('"', text.find(':', at));
    const std::size_t q2 = text.find('"', q1 + 1);
    const std::size_t open = text.find('[', text.find("\"start\"", q2));
    int row = 0;
    int col = 0;
    std::sscanf(text.c_str() + open, "[%d ,%d", &row, &col);
    robots.push_back({text.substr(q1 + 1, q2 - q1 - 1), {row, col}});
  }
  return Problem(Grid::from_ascii(lines), robots);
}

MapSpec varied_spec(int k, std::uint64_t first_seed) {
  static constexpr int kSizes[][2] = {{1, 9},   {3, 3},   {8, 8},   {12, 17},
                                      {20, 20}, {25, 31}, {40, 40}, {48, 36}};
  static constexpr double kShares[] = {0.0, 0.05, 0.15, 0.3, 0.45};
  static constexpr int kRobots[] = {1, 2, 3, 4, 6, 8, 16, 64};
  MapSpec spec;
  const auto& size = kSizes[k % 8];
  spec.rows = size[0];
  spec.cols = size[1];
  spec.obstacle_share = kShares[(k / 8) % 5];
  spec.robots = kRobots[(k / 3) % 8];
  spec.seed = first_seed + static_cast<std::uint64_t>(k);
  return spec;
}

}  // namespace gridsweep::testing_support
