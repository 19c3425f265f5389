// PlanMemo: answers come back for exactly the inputs they were stored for.
#include "core/refine/plan_memo.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace gridsweep {
namespace {

using refine_detail::kEveryVariant;
using refine_detail::PathEffort;
using refine_detail::PathVariant;
using refine_detail::PlanMemo;

PlanMemo::Answer answer_through(std::vector<Cell> cells) {
  return PlanMemo::Answer{
      .path = CoveragePath{std::move(cells)},
      .chosen = PathVariant{.parity = 1, .rows_first = 0, .kind = PathVariant::Kind::kCycles}};
}

TEST(PlanMemo, FindsAnAnswerOnlyForTheRobotCellsAndEffortItWasStoredFor) {
  PlanMemo memo;
  const std::vector<int> cells{3, 4, 5};
  const PathEffort effort{.variant = kEveryVariant, .walks = true};
  memo.store(0, cells, effort, answer_through({{0, 3}, {0, 4}, {0, 5}}));
  const PlanMemo::Answer* found = memo.find(0, cells, effort);
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->path.cells.size(), 3U);
  EXPECT_EQ(found->chosen.parity, 1);
  EXPECT_EQ(memo.find(1, cells, effort), nullptr) << "another robot";
  EXPECT_EQ(memo.find(0, {3, 4}, effort), nullptr) << "other cells";
  PathEffort polished = effort;
  polished.polish_kicks = 0;
  EXPECT_EQ(memo.find(0, cells, polished), nullptr) << "polished, 0 kicks, is not unpolished";
  PathEffort other_seed = polished;
  other_seed.polish_seed = 2;
  memo.store(0, cells, polished, answer_through({{0, 3}}));
  EXPECT_EQ(memo.find(0, cells, other_seed), nullptr) << "another polish seed";
  EXPECT_NE(memo.find(0, cells, effort), nullptr) << "the first answer is still there";
}

TEST(PlanMemo, StartsAfreshOnceItHoldsItsCells) {
  PlanMemo memo(4);
  const PathEffort effort{.variant = kEveryVariant, .walks = false};
  memo.store(0, {1, 2, 3}, effort, answer_through({{0, 1}}));
  memo.store(1, {7}, effort, answer_through({{0, 7}}));
  ASSERT_NE(memo.find(0, {1, 2, 3}, effort), nullptr);
  memo.store(2, {8, 9}, effort, answer_through({{0, 8}}));
  EXPECT_EQ(memo.find(0, {1, 2, 3}, effort), nullptr);
  EXPECT_EQ(memo.find(1, {7}, effort), nullptr);
  EXPECT_NE(memo.find(2, {8, 9}, effort), nullptr);
}

}  // namespace
}  // namespace gridsweep
