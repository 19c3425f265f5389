#include "core/validate.hpp"

#include <cmath>

#include "core/breadth_first.hpp"
#include "core/metrics.hpp"

namespace gridsweep {

namespace {

class Checker {
 public:
  Checker(const Problem& problem, const Plan& plan) : problem_(problem), plan_(plan) {}

  std::vector<Violation> run() {
    if (!check_shapes()) return out_;
    check_owners();
    count_area_cells();
    for (int r = 0; r < problem_.robot_count(); ++r) {
      check_sub_area(r);
      check_path(r);
    }
    check_coverage();
    check_figures();
    return out_;
  }

 private:
  const std::string& id(int r) const { return problem_.robots()[static_cast<std::size_t>(r)].id; }
  void fail(std::string rule, std::string message) { out_.push_back({std::move(rule), std::move(message)}); }

  bool check_shapes() {
    if (plan_.partition.owner.size() != static_cast<std::size_t>(problem_.grid().size())) {
      fail("partition-shape", "partition has " + std::to_string(plan_.partition.owner.size()) +
                                  " cells, the grid " + std::to_string(problem_.grid().size()));
    }
    if (plan_.paths.size() != problem_.robots().size()) {
      fail("path-count", std::to_string(plan_.paths.size()) + " paths for " +
                             std::to_string(problem_.robots().size()) + " robots");
    }
    return out_.empty();
  }

  void check_owners() {
    const Grid& grid = problem_.grid();
    for (int i = 0; i < grid.size(); ++i) {
      const int owner = plan_.partition.owner_of(i);
      const std::string where = to_string(grid.cell(i));
      if (!grid.is_free(i) && owner != kNoOwner) {
        fail("obstacle-unowned", "obstacle " + where + " is assigned to robot '" + id(owner) + "'");
      } else if (owner >= problem_.robot_count() || owner < kNoOwner ||
                 (owner == kNoOwner && problem_.to_cover(i))) {
        // A free cell that needs no cover may be in nobody's sub-area.
        fail("cell-owned", "cell to cover " + where + " has no owner");
      }
    }
  }

  void check_sub_area(int r) {
    const Grid& grid = problem_.grid();
    const int start = problem_.start_index(r);
    if (plan_.partition.owner_of(start) != r) {
      fail("start-in-area", "robot '" + id(r) + "' does not own its start " + to_string(grid.cell(start)));
      return;
    }
    const std::vector<int>& reached =
        search_.search(std::span(&start, 1), [&](int, int to) { return plan_.partition.owner_of(to) == r; });
    // Reaching as many cells as the robot owns is reaching them all; only
    // a sub-area in pieces costs a pass over the grid, to name a cell.
    if (static_cast<int>(reached.size()) == area_cells_[static_cast<std::size_t>(r)]) return;
    for (int i = 0; i < grid.size(); ++i) {
      if (plan_.partition.owner_of(i) == r && !search_.reached(i)) {
        fail("area-connected", "robot '" + id(r) + "' owns " + to_string(grid.cell(i)) +
                                   ", which is not connected to its start");
        return;
      }
    }
  }

  void count_area_cells() {
    area_cells_.assign(static_cast<std::size_t>(problem_.robot_count()), 0);
    for (const int owner : plan_.partition.owner) {
      if (owner >= 0 && owner < problem_.robot_count()) ++area_cells_[static_cast<std::size_t>(owner)];
    }
  }

  void check_path(int r) {
    const Grid& grid = problem_.grid();
    const auto& cells = plan_.paths[static_cast<std::size_t>(r)].cells;
    const Cell start = problem_.robots()[static_cast<std::size_t>(r)].start;
    if (cells.empty() || cells.front() != start) {
      fail("path-start", "the path of robot '" + id(r) + "' does not begin at its start " + to_string(start));
      return;
    }
    for (std::size_t s = 0; s < cells.size(); ++s) {
      const Cell c = cells[s];
      if (!grid.is_free(c)) {
        fail("path-free", "robot '" + id(r) + "' enters " + to_string(c) + ", not a free cell, at step " +
                              std::to_string(s));
        return;
      }
      if (plan_.partition.owner_of(grid.index(c)) != r) {
        fail("path-in-area", "robot '" + id(r) + "' leaves its sub-area at " + to_string(c) + " at step " +
                                 std::to_string(s));
        return;
      }
      if (s > 0 && std::abs(c.row - cells[s - 1].row) + std::abs(c.col - cells[s - 1].col) != 1) {
        fail("path-adjacent", "robot '" + id(r) + "' jumps from " + to_string(cells[s - 1]) + " to " +
                                  to_string(c) + " at step " + std::to_string(s));
        return;
      }
    }
  }

  void check_coverage() {
    const Grid& grid = problem_.grid();
    std::vector<bool> covered(static_cast<std::size_t>(grid.size()), false);
    for (const CoveragePath& path : plan_.paths) {
      for (const Cell c : path.cells) {
        if (grid.contains(c)) covered[static_cast<std::size_t>(grid.index(c))] = true;
      }
    }
    int missed = 0;
    for (int i = 0; i < grid.size(); ++i) {
      if (problem_.to_cover(i) && !covered[static_cast<std::size_t>(i)] && missed++ < 5) {
        fail("full-coverage", "cell to cover " + to_string(grid.cell(i)) + " is on no path");
      }
    }
  }

  void check_figures() {
    Plan recomputed = plan_;
    compute_metrics(problem_, recomputed);
    for (std::size_t r = 0; r < recomputed.robots.size(); ++r) {
      const RobotFigures& want = recomputed.robots[r];
      const RobotFigures& got = r < plan_.robots.size() ? plan_.robots[r] : RobotFigures{-1, -1, -1};
      if (want.area_cells != got.area_cells || want.length != got.length || want.turns != got.turns) {
        fail("figures", "robot '" + id(static_cast<int>(r)) + "' reports " + std::to_string(got.area_cells) +
                            " cells, length " + std::to_string(got.length) + ", " +
                            std::to_string(got.turns) + " turns; recomputed " +
                            std::to_string(want.area_cells) + ", " + std::to_string(want.length) + ", " +
                            std::to_string(want.turns));
      }
    }
    const Metrics& want = recomputed.metrics;
    const Metrics& got = plan_.metrics;
    if (want.llp != got.llp || want.tpt != got.tpt || want.lower_bound != got.lower_bound ||
        want.total_length != got.total_length || want.free_cells != got.free_cells ||
        want.robots != got.robots) {
      fail("figures", "metrics report llp " + std::to_string(got.llp) + ", tpt " + std::to_string(got.tpt) +
                          ", lower bound " + std::to_string(got.lower_bound) + "; recomputed " +
                          std::to_string(want.llp) + ", " + std::to_string(want.tpt) + ", " +
                          std::to_string(want.lower_bound));
    }
  }

  const Problem& problem_;
  const Plan& plan_;
  std::vector<Violation> out_;
  /// One search for every sub-area: each resets only what the last reached.
  BreadthFirst search_{problem_.grid()};
  std::vector<int> area_cells_;  ///< cells each robot owns
};

}  // namespace

std::vector<Violation> validate(const Problem& problem, const Plan& plan) {
  return Checker(problem, plan).run();
}

}  // namespace gridsweep
