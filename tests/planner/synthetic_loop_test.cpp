// The planner in a kinematic loop on synthetic scans (no Bullet, no dynamics): a point vehicle
// moves 0.2 m per 10 Hz cycle along the returned path. Checks the pieces work together: map
// insertion -> frontiers -> stages -> paths that reach the goal without touching obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>


#include "fpas/common/rng.h"
#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/testing/synthetic_scan.h"

namespace fpas::planner {
namespace {

using testing::Box;
using testing::Cylinder;
using testing::SyntheticWorld;

struct LoopOutcome {
  PlanStatus final_status = PlanStatus::kNoPath;
  std::string unreachable_reason;
  Vec2 final_position_m = Vec2::Zero();
  int cycles = 0;
  double travelled_m = 0.0;
  double min_clearance_m = 1e9;
  int replanning_cycles = 0;
  double map_ms = 0.0;   // summed; steady-clock, for the printed summary only (never asserted)
  double plan_ms = 0.0;
  std::size_t graph_nodes = 0;
  void Print(const char* name) const {
    std::printf("%s: %d cycles, %.1f m, min clearance %.2f m, %d replanning cycles, graph %zu nodes, "
                "map %.2f ms/scan, plan %.2f ms/cycle\n",
                name, cycles, travelled_m, min_clearance_m, replanning_cycles, graph_nodes, map_ms / cycles,
                plan_ms / cycles);
  }
};

double Clearance(const SyntheticWorld& world, const Vec2& p) {
  double c = 1e9;
  for (const Cylinder& cyl : world.cylinders) c = std::min(c, (p - cyl.center_m).norm() - cyl.radius_m);
  for (const Box& b : world.boxes) {
    const Vec2 lo = b.min_m.head<2>();
    const Vec2 hi = b.max_m.head<2>();
    const Vec2 q = p.cwiseMax(lo).cwiseMin(hi);
    c = std::min(c, (p - q).norm());
  }
  return c;
}

LoopOutcome Drive(FpasPlanner& planner, const SyntheticWorld& world, Pose2& pose, const Vec2& goal, int max_cycles) {
  LoopOutcome out;
  for (out.cycles = 0; out.cycles < max_cycles; ++out.cycles) {
    planner.UpdateMap(testing::SimulateScan(world, Vec3(pose.position_m.x(), pose.position_m.y(), 0.75)), pose);
    const PlanResult r = planner.Plan(pose, goal);
    out.map_ms += planner.Diagnostics().map_update_ms;
    out.plan_ms += planner.Diagnostics().plan_ms;
    out.graph_nodes = planner.Diagnostics().graph_node_count;
    out.final_status = r.status;
    out.unreachable_reason = r.unreachable_reason;
    out.final_position_m = pose.position_m;
    if (r.status == PlanStatus::kGoalReached || r.status == PlanStatus::kUnreachable) break;
    if (r.status != PlanStatus::kPathFound) continue;
    out.replanning_cycles += r.stage == Stage::kReplanning ? 1 : 0;
    // Move 0.2 m along the path (a perfect follower).
    double budget = 0.2;
    Vec2 p = pose.position_m;
    for (std::size_t i = 1; i < r.path.size() && budget > 1e-9; ++i) {
      const Vec2 d = r.path[i] - p;
      const double step = std::min(budget, d.norm());
      if (d.norm() > 1e-9) p += d / d.norm() * step;
      budget -= step;
    }
    out.travelled_m += (p - pose.position_m).norm();
    pose.position_m = p;
    out.min_clearance_m = std::min(out.min_clearance_m, Clearance(world, p));
  }
  return out;
}

LoopOutcome Drive(const SyntheticWorld& world, const Vec2& start, const Vec2& goal, int max_cycles) {
  FpasPlanner planner;
  Pose2 pose{start, 0.0};
  return Drive(planner, world, pose, goal, max_cycles);
}

SyntheticWorld Forest(const std::vector<Vec2>& keep_clear) {
  SyntheticWorld world;
  Rng rng(21);
  while (world.cylinders.size() < 60) {
    const Vec2 c(rng.Uniform(-10.0, 50.0), rng.Uniform(-20.0, 20.0));
    bool clear = true;
    for (const Vec2& k : keep_clear) clear = clear && (c - k).norm() >= 3.0;
    if (clear) world.cylinders.push_back({c, 0.3, 6.0});
  }
  return world;
}

TEST(SyntheticLoop, CrossesAForestToTheGoal) {
  const SyntheticWorld world = Forest({Vec2(0, 0), Vec2(40, 0)});
  const LoopOutcome out = Drive(world, Vec2(0, 0), Vec2(40, 0), 600);
  out.Print("forest");
  EXPECT_EQ(out.final_status, PlanStatus::kGoalReached) << "after " << out.cycles << " cycles";
  EXPECT_GT(out.min_clearance_m, 0.25);
  EXPECT_LT(out.travelled_m, 60.0);
}

TEST(SyntheticLoop, SequentialGoalsReuseTheMapAndTheGraph) {
  const std::vector<Vec2> goals{Vec2(30, 5), Vec2(0, 0), Vec2(30, -10)};
  const SyntheticWorld world = Forest({Vec2(0, 0), goals[0], goals[2]});
  FpasPlanner planner;
  Pose2 pose{Vec2(0, 0), 0.0};
  std::size_t graph_nodes = 0;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const LoopOutcome out = Drive(planner, world, pose, goals[g], 600);
    out.Print(("goal " + std::to_string(g)).c_str());
    EXPECT_EQ(out.final_status, PlanStatus::kGoalReached) << "goal " << g << " after " << out.cycles << " cycles";
    EXPECT_GT(out.min_clearance_m, 0.25);
    EXPECT_GE(out.graph_nodes, graph_nodes);  // the graph persists across goals
    graph_nodes = out.graph_nodes;
  }
}

TEST(SyntheticLoop, BacksOutOfAUShapedTrap) {
  SyntheticWorld world;
  // A U open toward the start: the goal is straight behind its closed end.
  world.boxes.push_back(Box{Vec3(10.0, -6.0, 0.0), Vec3(10.4, 6.0, 2.5)});
  world.boxes.push_back(Box{Vec3(2.0, 5.6, 0.0), Vec3(10.4, 6.0, 2.5)});
  world.boxes.push_back(Box{Vec3(2.0, -6.0, 0.0), Vec3(10.4, -5.6, 2.5)});
  const LoopOutcome out = Drive(world, Vec2(4, 0), Vec2(25, 0), 1200);
  out.Print("u-trap");
  EXPECT_EQ(out.final_status, PlanStatus::kGoalReached) << "after " << out.cycles << " cycles";
  EXPECT_GT(out.min_clearance_m, 0.25);
}

// A soak run, not part of the suite: --gtest_also_run_disabled_tests --gtest_filter=*Soak*.
TEST(SyntheticLoop, DISABLED_SoakLongForestRoute) {
  SyntheticWorld world;
  Rng rng(5);
  while (world.cylinders.size() < 500) {
    const Vec2 c(rng.Uniform(-10.0, 160.0), rng.Uniform(-30.0, 30.0));
    if ((c - Vec2(0, 0)).norm() > 3.0 && (c - Vec2(150, 0)).norm() > 3.0) world.cylinders.push_back({c, 0.3, 6.0});
  }
  FpasOptions options;
  if (const char* m = std::getenv("FPAS_SOAK_MAINTENANCE")) options.shared.map.maintenance_every_scans = std::atoi(m);
  FpasPlanner planner(options);
  Pose2 pose{Vec2(0, 0), 0.0};
  for (int leg = 0; leg < 5; ++leg) {
    const LoopOutcome out = Drive(planner, world, pose, Vec2(30.0 * (leg + 1), 0.0), 600);
    out.Print(("leg " + std::to_string(leg)).c_str());
  }
  std::printf("octree: %zu leaves, %.1f MB; %zu global frontiers\n", planner.Map().LeafCount(),
              static_cast<double>(planner.Map().MemoryUsageBytes()) / 1e6,
              planner.Diagnostics().global_frontiers.size());
}

TEST(SyntheticLoop, EscapesALongDeadEndCorridor) {
  SyntheticWorld world;
  // A 3 m wide, 22 m long corridor pointing at the goal, closed at its far end: its end is out of
  // sensing range from the mouth, so the vehicle drives in, finds the dead end, and must backtrack.
  world.boxes.push_back(Box{Vec3(0.0, 1.5, 0.0), Vec3(22.0, 1.8, 2.5)});
  world.boxes.push_back(Box{Vec3(0.0, -1.8, 0.0), Vec3(22.0, -1.5, 2.5)});
  world.boxes.push_back(Box{Vec3(22.0, -1.8, 0.0), Vec3(22.3, 1.8, 2.5)});
  FpasOptions options;
  FpasPlanner planner(options);
  Pose2 pose{Vec2(-3, 0), 0.0};
  const LoopOutcome out = Drive(planner, world, pose, Vec2(35, 0), 1500);
  out.Print("dead-end");
  EXPECT_EQ(out.final_status, PlanStatus::kGoalReached) << "after " << out.cycles << " cycles";
  // What the map guarantees a point on a path: the 0.4 m inflation, less the cell geometry (a
  // wall's end can lie 0.15 m from its cell's centre, a path point 0.2 m from its own cell's).
  // Coming out of this corridor the path rounds the wall's end at 0.22 m.
  EXPECT_GT(out.min_clearance_m, 0.2);
  EXPECT_LT(out.travelled_m, 250.0) << "a wander in the corridor (before the no-alternation rule: 300 m, no arrival)";
}

TEST(SyntheticLoop, ReachesAGoalBehindAHundredMetreWallAndNeverCallsItUnreachable) {
  SyntheticWorld world;
  // The straight line to the goal is blocked by a 100 m wall; the way round its north or south
  // end is about 100 m. A Euclidean cost-to-go prices every frontier along the wall as 10 m from
  // the goal; the drive through the map knows better.
  world.boxes.push_back(Box{Vec3(10.0, -50.0, 0.0), Vec3(10.4, 50.0, 2.5)});
  // Bounded, as every world of the closed loop is (it sets the region from the world's bounds).
  FpasOptions options;
  options.shared.map.traversability.region_min_m = Vec2(-30.0, -70.0);
  options.shared.map.traversability.region_max_m = Vec2(50.0, 70.0);
  FpasPlanner planner(options);
  Pose2 pose{Vec2(0, 0), 0.0};
  const LoopOutcome out = Drive(planner, world, pose, Vec2(20, 0), 4000);
  out.Print("hundred-metre wall");
  EXPECT_EQ(out.final_status, PlanStatus::kGoalReached)
      << "after " << out.cycles << " cycles: " << ToString(out.final_status) << " " << out.unreachable_reason;
  EXPECT_GT(out.min_clearance_m, 0.25);
  EXPECT_LT(out.travelled_m, 2.0 * 2.0 * std::hypot(10.0, 50.0)) << "a wander, not a detour";
}

}  // namespace
}  // namespace fpas::planner
