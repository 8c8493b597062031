#include <gtest/gtest.h>

#include "fpas/planner/gain.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::FillDisc;
using testing::FillRect;

TEST(Gain, CountsVisibleUnknownCellsOnce) {
  TraversabilityGrid grid(0.3);
  // Everything known free except a 3 x 3 m unknown square east of the node (10 x 10 cells).
  FillDisc(grid, Vec2::Zero(), 12.0, CellState::kFree);
  FillRect(grid, Vec2(1.0, -1.5), Vec2(4.0, 1.5), CellState::kUnknown);
  GainEvaluator gain(GainOptions{5.0, 720, 1});
  // Dense rays see every unknown cell of the square; each is counted once.
  EXPECT_EQ(gain.Gain(grid, Vec2::Zero()), 100);
  // Far from it (beyond the 5 m radius) nothing is unknown.
  EXPECT_EQ(gain.Gain(grid, Vec2(-5.0, 0.0)), 0);
}

TEST(Gain, ObstaclesBlockTheViewUnknownDoesNot) {
  TraversabilityGrid grid(0.3);
  FillDisc(grid, Vec2::Zero(), 8.0, CellState::kFree);
  FillRect(grid, Vec2(1.0, -1.5), Vec2(4.0, 1.5), CellState::kUnknown);
  GainEvaluator gain(GainOptions{5.0, 720, 1});
  const int open_view = gain.Gain(grid, Vec2::Zero());
  // A wall between the node and the square hides it.
  FillRect(grid, Vec2(0.5, -3.0), Vec2(0.8, 3.0), CellState::kObstacle);
  EXPECT_EQ(gain.Gain(grid, Vec2::Zero()), 0);
  EXPECT_EQ(open_view, 100);
}

TEST(Gain, BelowTheMinimumIsZero) {
  TraversabilityGrid grid(0.3);
  FillDisc(grid, Vec2::Zero(), 8.0, CellState::kFree);
  FillRect(grid, Vec2(1.0, -0.2), Vec2(1.6, 0.2), CellState::kUnknown);  // a few cells
  GainEvaluator strict(GainOptions{5.0, 720, 10});
  GainEvaluator lax(GainOptions{5.0, 720, 1});
  const int few = lax.Gain(grid, Vec2::Zero());
  EXPECT_GT(few, 0);
  EXPECT_LT(few, 10);
  EXPECT_EQ(strict.Gain(grid, Vec2::Zero()), 0);
}

}  // namespace
}  // namespace fpas::planner
