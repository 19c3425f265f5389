#include "core/problem.hpp"

#include <set>
#include <stdexcept>

#include "core/breadth_first.hpp"

namespace gridsweep {

namespace {

void check_robots(const Grid& grid, const std::vector<Robot>& robots) {
  if (robots.empty()) throw std::invalid_argument("a problem needs at least one robot");
  if (static_cast<int>(robots.size()) > grid.free_count()) {
    throw std::invalid_argument(std::to_string(robots.size()) + " robots but only " +
                                std::to_string(grid.free_count()) + " free cells");
  }
  std::set<std::string> ids;
  std::set<Cell> starts;
  for (const Robot& robot : robots) {
    if (robot.id.empty()) throw std::invalid_argument("robot id must not be empty");
    if (!ids.insert(robot.id).second)
      throw std::invalid_argument("robot id '" + robot.id + "' is used twice");
    if (!grid.contains(robot.start)) {
      throw std::invalid_argument("robot '" + robot.id + "' starts outside the grid at " +
                                  to_string(robot.start));
    }
    if (!grid.is_free(robot.start)) {
      throw std::invalid_argument("robot '" + robot.id + "' starts on an obstacle at " +
                                  to_string(robot.start));
    }
    if (!starts.insert(robot.start).second) {
      throw std::invalid_argument("robot '" + robot.id + "' shares its start " + to_string(robot.start));
    }
    if (!(robot.speed > 0.0)) throw std::invalid_argument("robot '" + robot.id + "' needs a positive speed");
  }
}

}  // namespace

Problem::Problem(Grid grid, std::vector<Robot> robots) : grid_(std::move(grid)), robots_(std::move(robots)) {
  check_robots(grid_, robots_);
  cover_count_ = grid_.free_count();
}

Problem::Problem(Grid grid, std::vector<Robot> robots, std::vector<bool> no_cover)
    : Problem(std::move(grid), std::move(robots)) {
  if (no_cover.empty()) return;
  if (no_cover.size() != static_cast<std::size_t>(grid_.size()))
    throw std::invalid_argument("the mask of cells to cover needs one entry per cell");
  // A mask that skips no free cell is the same problem as no mask: keeping
  // it empty keeps such problems on the exact path of unmasked ones.
  bool skips_any = false;
  for (int i = 0; i < grid_.size(); ++i)
    skips_any = skips_any || (grid_.is_free(i) && no_cover[static_cast<std::size_t>(i)]);
  if (!skips_any) return;
  no_cover_ = std::move(no_cover);
  cover_count_ = 0;
  for (int i = 0; i < grid_.size(); ++i) cover_count_ += to_cover(i) ? 1 : 0;
}

std::vector<int> Problem::start_indices() const {
  std::vector<int> starts;
  starts.reserve(robots_.size());
  for (int r = 0; r < robot_count(); ++r) starts.push_back(start_index(r));
  return starts;
}

std::vector<int> Problem::unreached(bool cover) const {
  BreadthFirst search(grid_);
  search.search(start_indices());
  std::vector<int> out;
  for (int i = 0; i < grid_.size(); ++i) {
    if (grid_.is_free(i) && to_cover(i) == cover && !search.reached(i)) out.push_back(i);
  }
  return out;
}

std::vector<int> Problem::unreachable_cells() const { return unreached(true); }

std::vector<int> Problem::unreachable_skipped_cells() const {
  if (covers_every_free_cell()) return {};
  return unreached(false);
}

}  // namespace gridsweep
