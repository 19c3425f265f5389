#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/coverage/coverage_path.hpp"
#include "core/refine/area_path.hpp"

namespace gridsweep::refine_detail {

/// plan_area_path's answers by their inputs, for one refine call. A plan is
/// a function of the robot, its cells and the effort alone, and the search
/// proposes many a hand-over again after other moves changed nothing
/// around it. Holds at most max_cells cells of sub-areas in all and starts
/// afresh when full, which keeps it cheap and changes no answer.
class PlanMemo {
 public:
  struct Answer {
    CoveragePath path;
    PathVariant chosen;
  };

  explicit PlanMemo(std::size_t max_cells = std::size_t{1} << 20U) : max_cells_(max_cells) {}

  /// The answer stored for exactly these inputs; null when there is none.
  const Answer* find(int robot, const std::vector<int>& cells, const PathEffort& effort) const;
  void store(int robot, const std::vector<int>& cells, const PathEffort& effort, Answer answer);

 private:
  struct Entry {
    int robot;
    PathEffort effort;
    std::vector<int> cells;
    Answer answer;
  };

  std::unordered_map<std::uint64_t, std::vector<Entry>> answers_;
  std::size_t held_ = 0;
  std::size_t max_cells_;
};

}  // namespace gridsweep::refine_detail
