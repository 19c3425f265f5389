#include "tests/support/drawn_map.hpp"

#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "tests/support/map_regions.hpp"

namespace gridsweep::testing_support {
namespace {

constexpr std::string_view kRobotMarkers = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";

std::string marker_text(std::size_t robot) { return std::string("'") + kRobotMarkers[robot] + "'"; }

/// The start of each marker's robot, by robot index; each marker found is
/// drawn over with '.', the free cell under it.
std::vector<std::optional<Cell>> take_robot_starts(std::vector<std::string>& rows) {
  std::vector<std::optional<Cell>> starts(kRobotMarkers.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const std::size_t robot = kRobotMarkers.find(rows[r][c]);
      if (robot == std::string_view::npos) continue;
      const Cell start{static_cast<int>(r), static_cast<int>(c)};
      if (starts[robot]) {
        throw std::invalid_argument("robot marker " + marker_text(robot) + " is drawn twice, at " +
                                    to_string(*starts[robot]) + " and " + to_string(start));
      }
      starts[robot] = start;
      rows[r][c] = '.';
    }
  }
  return starts;
}

std::vector<Robot> robots_in_marker_order(const std::vector<std::optional<Cell>>& starts) {
  std::vector<Robot> robots;
  while (robots.size() < starts.size() && starts[robots.size()]) {
    robots.push_back(Robot{numbered_robot_id(static_cast<int>(robots.size())), *starts[robots.size()]});
  }
  for (std::size_t later = robots.size(); later < starts.size(); ++later) {
    if (starts[later]) {
      throw std::invalid_argument("robot marker " + marker_text(later) + " is drawn but " +
                                  marker_text(robots.size()) + " is not; markers go in the order 0-9A-Z");
    }
  }
  return robots;
}

}  // namespace

std::vector<std::string> drawing_rows(std::string_view drawing) {
  std::vector<std::string> rows;
  std::istringstream in{std::string(drawing)};
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) rows.push_back(line);
  }
  return rows;
}

Problem drawn_problem(const std::string& drawing) {
  std::vector<std::string> rows = drawing_rows(drawing);
  const std::vector<Robot> robots = robots_in_marker_order(take_robot_starts(rows));
  return Problem(Grid::from_ascii(rows), robots);
}

}  // namespace gridsweep::testing_support
