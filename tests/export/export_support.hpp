#pragma once

#include <algorithm>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/request.hpp"
#include "api/response.hpp"
#include "core/planner.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep::api::testing {

/// Rows of a map drawn as an ASCII raw string ('.' free, '#' obstacle); the
/// newline right after R"( is skipped.
inline std::vector<std::string> ascii_rows(std::string_view ascii) {
  std::vector<std::string> rows;
  std::string row;
  for (char ch : ascii) {
    if (ch != '\n') {
      row += ch;
      continue;
    }
    if (!row.empty()) rows.push_back(row);
    row.clear();
  }
  if (!row.empty()) rows.push_back(row);
  return rows;
}

struct RobotAt {
  RobotAt(std::string robot_id, Cell start_cell, std::optional<double> speed = std::nullopt,
          double turn = 0.0)
      : id(std::move(robot_id)), start(start_cell), speed_m_per_s(speed), turn_time_s(turn) {}
  std::string id;
  Cell start;
  std::optional<double> speed_m_per_s;
  double turn_time_s = 0.0;
};

/// A request whose map came in world units: the grid of `ascii` placed in
/// the map frame by `cell_m` and `origin`, as the map parser would set it.
inline PlanRequest world_request(std::string_view ascii, const std::vector<RobotAt>& robots, double cell_m,
                                 Pose2D origin, std::string frame_id = "map") {
  const Grid grid = Grid::from_ascii(ascii_rows(ascii));
  std::vector<Robot> core_robots;
  std::vector<RobotMotion> motion;
  for (const RobotAt& robot : robots) {
    core_robots.push_back({robot.id, robot.start, 1.0});
    motion.push_back({robot.speed_m_per_s, robot.turn_time_s});
  }
  PlanOptions options;
  // Some test maps wall cells in; they are left out as -1.
  options.unreachable = UnreachablePolicy::kIgnore;
  PlanRequest request{Problem(grid, core_robots), options, 30'000,      std::nullopt,
                      std::move(frame_id),        motion,  std::nullopt};
  request.frame = MapFrame{cell_m, origin, grid.rows(), grid.cols()};
  return request;
}

/// The response document the service would store for the request.
inline nlohmann::json planned(const PlanRequest& request, const std::string& id = "") {
  nlohmann::json response = plan_to_json(request, gridsweep::plan(request.problem, request.options));
  if (!id.empty()) response["id"] = id;
  return response;
}

/// A response's path ([[row, col], ...]) as cells.
inline std::vector<Cell> cells_of(const nlohmann::json& path) {
  std::vector<Cell> cells;
  for (const auto& cell : path) cells.push_back({cell.at(0).get<int>(), cell.at(1).get<int>()});
  return cells;
}

/// Maps the tests run every export on: open floor, a hole in the middle, a
/// diagonal pinch, and a corridor.
inline const std::vector<std::string_view>& test_maps() {
  static const std::vector<std::string_view> maps = {
      R"(
........
........
........
........
)",
      R"(
..........
..........
...####...
...#..#...
...####...
..........
)",
      R"(
.....#....
.....#....
..#.......
.#.#.####.
..#.......
.........#
)",
      R"(
#..........#
#.########.#
#..........#
)"};
  return maps;
}

/// The free cells of a map in scan order, for placing robots.
inline std::vector<Cell> free_cells(std::string_view ascii) {
  const auto rows = ascii_rows(ascii);
  std::vector<Cell> cells;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    for (int c = 0; c < static_cast<int>(rows[r].size()); ++c) {
      if (rows[r][c] == '.') cells.push_back({r, c});
    }
  }
  return cells;
}

/// Robots on distinct free cells drawn with the seed; every other one has
/// a speed in metres.
inline std::vector<RobotAt> seeded_robots(std::string_view ascii, int count, unsigned seed) {
  std::vector<Cell> cells = free_cells(ascii);
  std::mt19937 engine(seed);
  std::shuffle(cells.begin(), cells.end(), engine);
  std::vector<RobotAt> robots;
  for (int i = 0; i < count && i < static_cast<int>(cells.size()); ++i) {
    robots.push_back({testing_support::numbered_robot_id(i + 1), cells[static_cast<std::size_t>(i)],
                      i % 2 == 0 ? std::optional<double>(0.5 + 0.25 * i) : std::nullopt, 0.75 * i});
  }
  return robots;
}

}  // namespace gridsweep::api::testing
