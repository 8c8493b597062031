// Alg. 1 and Eq. 2-8 as pure functions, pinned on hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "fpas/planner/fpas_equations.h"

namespace fpas::planner {
namespace {

Frontier At(double x, double y) { return Frontier{Vec2(x, y), 0.0, 5}; }

TEST(Sigmoid, MatchesEquation3) {
  EXPECT_DOUBLE_EQ(Sigmoid(0.0, 0.01, 10.0), 0.0);
  // k1 (1 / (1 + e^-1) - 1/2) = 0.01 * 0.2310585786...
  EXPECT_NEAR(Sigmoid(10.0, 0.01, 10.0), 0.002310585786300049, 1e-15);
  EXPECT_NEAR(Sigmoid(1e6, 2.0, 10.0), 1.0, 1e-12);  // saturates at k1 / 2
  EXPECT_NEAR(Sigmoid(-10.0, 0.01, 10.0), -Sigmoid(10.0, 0.01, 10.0), 1e-15);
  EXPECT_LT(Sigmoid(5.0, 0.01, 10.0), Sigmoid(20.0, 0.01, 10.0));  // gain fades near the goal
}

TEST(Objective, GoalDistAndObjMatchEquations2And4) {
  EXPECT_DOUBLE_EQ(GoalDist(4.0, Vec2(3.0, 0.0), Vec2(3.0, 4.0)), 8.0);
  EXPECT_DOUBLE_EQ(Objective(200.0, 0.01, 8.0), -6.0);
}

TEST(Openness, IsTheClampedRatioOfEquation7) {
  EXPECT_DOUBLE_EQ(Openness(0, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(Openness(10, 50.0), 0.2);
  EXPECT_DOUBLE_EQ(Openness(80, 50.0), 1.0);
  EXPECT_DOUBLE_EQ(Openness(3, 0.0), 0.0);
}

TEST(AdaptiveSpacing, WindowOfEquation8GrowsWithOpenness) {
  // delta_min = 1, delta_max = 3: closed space accepts (1, 3), fully open space (2, 6).
  EXPECT_FALSE(AdaptiveSpacingAccepts(1.0, 1.0, 3.0, 0.0));
  EXPECT_TRUE(AdaptiveSpacingAccepts(1.5, 1.0, 3.0, 0.0));
  EXPECT_FALSE(AdaptiveSpacingAccepts(1.5, 1.0, 3.0, 1.0));
  EXPECT_TRUE(AdaptiveSpacingAccepts(5.0, 1.0, 3.0, 1.0));
  EXPECT_FALSE(AdaptiveSpacingAccepts(3.0, 1.0, 3.0, 0.0));
  EXPECT_TRUE(AdaptiveSpacingAccepts(1.6, 1.0, 3.0, 0.5));   // window (1.5, 4.5)
  EXPECT_FALSE(AdaptiveSpacingAccepts(1.4, 1.0, 3.0, 0.5));
}

TEST(SelectStage, NoLocalFrontierMeansReplanning) {
  const auto d = SelectStage(Vec2::Zero(), Vec2(50, 0), {}, {At(-10, 0)}, 5.0, 1.0);
  EXPECT_EQ(d.stage, Stage::kReplanning);
  EXPECT_FALSE(d.best_local.has_value());
}

TEST(SelectStage, NoGlobalFrontierMeansReactiveTowardTheLocalOneClosestToTheGoal) {
  const auto d = SelectStage(Vec2::Zero(), Vec2(50, 0), {At(0, 15), At(15, 0), At(0, -15)}, {}, 5.0, 1.0);
  EXPECT_EQ(d.stage, Stage::kReactive);
  EXPECT_EQ(d.best_local, 1U);
}

TEST(SelectStage, GlobalFrontierThatWinsByBothMarginsTriggersReplanning) {
  // F_hat at (15, 0): 15 m from the robot, 35 m from the goal (50, 0). The global frontier at
  // (30, 20) is 36.1 m from the robot (> 15 + 5) and 28.3 m from the goal (< 35 + 1).
  const auto d = SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(-20, 0), At(30, 20)}, 5.0, 1.0);
  EXPECT_EQ(d.stage, Stage::kReplanning);
  EXPECT_EQ(d.trigger_global, 1U);
}

TEST(SelectStage, GlobalFrontierTooCloseToTheRobotDoesNotWin) {
  // (18, 5): 18.7 m from the robot, not beyond 15 + beta1 = 20: reactive, whatever its goal distance.
  const auto d = SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(18, 5)}, 5.0, 1.0);
  EXPECT_EQ(d.stage, Stage::kReactive);
  // With a smaller beta1 the same frontier wins.
  EXPECT_EQ(SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(18, 5)}, 3.0, 1.0).stage, Stage::kReplanning);
}

TEST(SelectStage, GlobalFrontierFartherFromTheGoalThanTheMarginDoesNotWin) {
  // (0, 30): 30 m from the robot (> 20) but 58.3 m from the goal, not < 35 + 1.
  const auto d = SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(0, 30)}, 5.0, 1.0);
  EXPECT_EQ(d.stage, Stage::kReactive);
  // beta2 is the literal "+ beta2 >" of Alg. 1: at (-25, 0) the frontier is 25 m from the robot
  // (> 20) and 75 m from the goal; a margin of 41 (> 75 - 35) lets it win, 39 does not.
  EXPECT_EQ(SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(-25, 0)}, 5.0, 41.0).stage, Stage::kReplanning);
  EXPECT_EQ(SelectStage(Vec2::Zero(), Vec2(50, 0), {At(15, 0)}, {At(-25, 0)}, 5.0, 39.0).stage, Stage::kReactive);
}

TEST(ClosestToGoal, IsEquation6WithSkips) {
  const std::vector<Frontier> fs{At(0, 0), At(9, 0), At(5, 5)};
  EXPECT_EQ(ClosestToGoal(fs, Vec2(10, 0)), 1U);
  EXPECT_EQ(ClosestToGoal(fs, Vec2(10, 0), {false, true, false}), 2U);
  EXPECT_FALSE(ClosestToGoal({}, Vec2(10, 0)).has_value());
}

TEST(SelectStage, FavourReactiveNeedsTheGlobalFrontierCloserToTheGoalByTheMargin) {
  // F_hat at (15, 0) is 35 m from the goal (50, 0); the global frontier is 40 m from the robot.
  const Vec2 goal(50, 0);
  auto stage = [&](const Vec2& global, StageMargin margin) {
    return SelectStage(Vec2::Zero(), goal, {At(15, 0)}, {At(global.x(), global.y())}, 5.0, 1.0, margin).stage;
  };
  // 35.5 m from the goal: 0.5 m farther than F_hat. Literal: within beta2, replanning; the
  // intent: not closer at all, reactive.
  const Vec2 slightly_farther(50.0 - 35.5 * std::cos(1.2), 35.5 * std::sin(1.2));
  ASSERT_GT(slightly_farther.norm(), 20.0);
  EXPECT_EQ(stage(slightly_farther, StageMargin::kLiteral), Stage::kReplanning);
  EXPECT_EQ(stage(slightly_farther, StageMargin::kFavourReactive), Stage::kReactive);
  // 34.5 m: closer, but by less than beta2 = 1 m: still reactive under the intent.
  const Vec2 slightly_closer(50.0 - 34.5 * std::cos(1.2), 34.5 * std::sin(1.2));
  EXPECT_EQ(stage(slightly_closer, StageMargin::kFavourReactive), Stage::kReactive);
  // 30 m: closer by 5 m > beta2: replanning under both readings.
  const Vec2 much_closer(50.0 - 30.0 * std::cos(1.2), 30.0 * std::sin(1.2));
  EXPECT_EQ(stage(much_closer, StageMargin::kLiteral), Stage::kReplanning);
  EXPECT_EQ(stage(much_closer, StageMargin::kFavourReactive), Stage::kReplanning);
  EXPECT_STREQ(ToString(StageMargin::kFavourReactive), "favour-reactive");
}

TEST(StageAfterDwell, HoldsTheNewStageUntilTheVehicleHasMovedOrWaited) {
  const Stage re = Stage::kReactive;
  const Stage rp = Stage::kReplanning;
  // Off (dwell 0): Alg. 1's choice.
  EXPECT_EQ(StageAfterDwell(rp, re, 0.1, 0, true, 0.0, 25), rp);
  // Moved 0.3 m since switching to reactive: held, both ways.
  EXPECT_EQ(StageAfterDwell(rp, re, 0.3, 2, true, 3.0, 25), re);
  EXPECT_EQ(StageAfterDwell(re, rp, 0.3, 2, true, 3.0, 25), rp);
  // Moved far enough, or waited long enough (a jammed vehicle): Alg. 1 decides again.
  EXPECT_EQ(StageAfterDwell(rp, re, 3.0, 2, true, 3.0, 25), rp);
  EXPECT_EQ(StageAfterDwell(rp, re, 0.3, 25, true, 3.0, 25), rp);
  // The reactive stage is not held with nothing local left to explore.
  EXPECT_EQ(StageAfterDwell(rp, re, 0.3, 2, false, 3.0, 25), rp);
  // Nothing held yet (a new goal, or only direct paths so far).
  EXPECT_EQ(StageAfterDwell(re, Stage::kNone, 0.0, 0, true, 3.0, 25), re);
}

TEST(CommittedSubgoal, KeepsTheLastSubgoalUnlessAnotherIsCloserByTheMargin) {
  const Vec2 goal(0, 40);
  const std::vector<Frontier> global = {At(-20, 0), At(21, 0)};  // 44.72 and 45.18 m from the goal
  const Vec2 east(21, 0);
  // Committed to the east one: kept, though the west one is 0.46 m closer to the goal.
  auto kept = CommittedSubgoal(east, global, {}, goal, 2.0, 3.0);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->position_m, east);
  // Its cluster's centroid moved 1.5 m: still the same frontier.
  kept = CommittedSubgoal(Vec2(21, 1.5), global, {}, goal, 2.0, 3.0);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->position_m, east);
  // Local again as the vehicle nears it: still kept.
  kept = CommittedSubgoal(east, {At(-20, 0)}, {At(21.5, 0)}, goal, 2.0, 3.0);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->position_m, Vec2(21.5, 0));
  // Beaten by more than the margin, gone from the map, or commitment off: re-pick.
  EXPECT_FALSE(CommittedSubgoal(east, global, {}, goal, 2.0, 0.3).has_value());
  EXPECT_FALSE(CommittedSubgoal(east, {At(-20, 0)}, {}, goal, 2.0, 3.0).has_value());
  EXPECT_FALSE(CommittedSubgoal(east, global, {}, goal, 2.0, 0.0).has_value());
  EXPECT_FALSE(CommittedSubgoal(std::nullopt, global, {}, goal, 2.0, 3.0).has_value());
}

TEST(SelectStage, CostToGoIgnoresAFrontierNearerTheGoalButFarBehindTheVehicle) {
  // The forest's third leg: F_hat 16 m ahead, 98 m from the goal; a global frontier 7 m nearer
  // the goal but 133 m away behind the vehicle.
  const Vec2 robot(51, 53);
  const Vec2 goal(-62, 45);
  const Frontier hat = At(35, 53);
  const Frontier behind = At(-41, -44);
  ASSERT_LT((behind.position_m - goal).norm() + 1.0, (hat.position_m - goal).norm());
  EXPECT_EQ(SelectStage(robot, goal, {hat}, {behind}, 5.0, 1.0, StageMargin::kLiteral).stage, Stage::kReplanning);
  EXPECT_EQ(SelectStage(robot, goal, {hat}, {behind}, 5.0, 1.0, StageMargin::kFavourReactive).stage, Stage::kReplanning);
  EXPECT_EQ(SelectStage(robot, goal, {hat}, {behind}, 5.0, 1.0, StageMargin::kCostToGo).stage, Stage::kReactive);
  // A global frontier that does shorten the drive still triggers replanning (F_hat leads away).
  const Frontier away = At(60, 60);
  const Frontier shortcut = At(20, 50);
  EXPECT_EQ(SelectStage(Vec2(55, 40), goal, {away}, {shortcut}, 5.0, 1.0, StageMargin::kCostToGo).stage, Stage::kReplanning);
  // And the replanning stage tries frontiers in cost-to-go order: (40, -20) is 30 m farther from
  // the goal than `behind` but 29 m cheaper to drive through.
  const std::vector<Frontier> global = {behind, At(40, -20)};
  EXPECT_EQ(ClosestToGoal(global, goal), std::optional<std::size_t>(0));
  EXPECT_EQ(LeastCostToGo(global, robot, goal), std::optional<std::size_t>(1));
  EXPECT_EQ(LeastCostToGo(global, robot, goal, {false, true}), std::optional<std::size_t>(0));
}

}  // namespace
}  // namespace fpas::planner
