#pragma once
// The one planner interface FPAS and every baseline implement, so the episode runner, the
// benchmarks and the renderer treat them alike. It names no concrete planner: registry.h owns the
// names and builds them. Drive it from the loop at the scan rate:
//
//   auto planner = MakePlanner("fpas", config);                     // registry.h
//   each scan (5 Hz):   planner->UpdateMap(scan, pose);            // timed: map_update_ms
//                       PlanResult r = planner->Plan(pose, goal);    // timed: plan_ms
//                       follow r.path (kPathFound), next goal (kGoalReached), stop (kUnreachable)
//
// The map, the global graph and the frontier sets persist across goals; just pass the next goal.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fpas/common/geometry.h"
#include "fpas/common/path.h"
#include "fpas/common/scan.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/stage.h"

namespace fpas::planner {

enum class PlanStatus {
  kPathFound,      ///< path holds waypoints from the vehicle onward
  kGoalReached,    ///< the vehicle is within goal_tolerance_m of the goal; path is empty
  kNoPath,         ///< nothing this cycle (e.g. no map yet, or a transient failure); hold position
  kUnreachable,    ///< no local or global frontier can lead to the goal any more (terminal)
};
const char* ToString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  Path2 path;      ///< from the vehicle position onward, waypoints <= path_spacing_m apart
  Stage stage = Stage::kNone;
  /// kUnreachable only: why ("enclosed": the known map walls the goal off; "no frontier left";
  /// "no path": the baselines' rule, no path for SharedPlannerOptions::unreachable_after_cycles).
  std::string unreachable_reason;
};

/// Where one planning cycle's time went (steady clock, ms); 0 for a phase a planner does not have.
struct PlanPhaseTimes {
  double layer = 0.0;       ///< the free-space view's update from the scans since the last cycle
  double cost_to_go = 0.0;  ///< FPAS's cost-to-go field repair (goal_distance map)
  double frontier = 0.0;
  double tree = 0.0;        ///< the RRT's re-root + expansion
  double gain = 0.0;        ///< Eq. 1-4 over the tree's nodes
  double graph = 0.0;       ///< fpas: the global graph's update and the stages; grid: its search; far: its graph update
};

/// What the renderer and the metrics read after each call. Positions are world-frame, z = ground.
struct PlannerDiagnostics {
  Stage stage = Stage::kNone;
  std::vector<Vec3> local_frontiers;
  std::vector<Vec3> global_frontiers;
  std::vector<Vec3> tree_nodes;       ///< the RRT, node 0 = root
  std::vector<int> tree_parents;      ///< parent index per tree node, -1 for the root
  std::vector<Vec3> graph_nodes;      ///< the global graph
  std::vector<std::pair<int, int>> graph_edges;
  std::optional<Vec3> subgoal;        ///< the replanning stage's chosen global frontier
  Path2 path;                         ///< the last returned path
  double openness = 0.0;              ///< Eq. 7 at the last cycle
  double best_objective = 0.0;        ///< Obj of the chosen reactive path
  bool reused_previous_path = false;  ///< no new path this cycle; the previous one still holds
  std::size_t graph_node_count = 0;
  std::size_t tree_node_count = 0;
  InsertStats last_insert;
  // Timings (steady clock, ms). Map insertion is timed separately from planning.
  double map_update_ms = 0.0;
  double plan_ms = 0.0;
  PlanPhaseTimes phase_ms;             ///< where plan_ms went
};

class Planner {
 public:
  virtual ~Planner() = default;
  /// Inserts a scan into the map (scan points and origin are world-frame).
  virtual void UpdateMap(const PointScan& scan, const Pose2& pose_estimate) = 0;
  /// One planning cycle toward goal.
  virtual PlanResult Plan(const Pose2& pose_estimate, const Vec2& goal_m) = 0;
  virtual const PlannerDiagnostics& Diagnostics() const = 0;
  virtual const OccupancyMap& Map() const = 0;
  /// Writes the OctoMap as .bt (octovis opens it).
  virtual void SaveMap(const std::string& path) = 0;
  virtual std::string_view Name() const = 0;
};

}  // namespace fpas::planner
