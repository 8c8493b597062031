#pragma once
// oracle: the omniscient optimum, a reference line rather than a contender. It plans once per goal
// on the world's ground truth (the obstacles of the vehicle's height band, rasterized by worlds/ and
// handed in through PlannerPrior), with the any-angle search the ground truth's optimum uses, and
// then follows that path. It still feeds its map every scan, so its map-update cost is measured
// like everybody's; it never plans on it.

#include <optional>

#include "fpas/common/occupancy_grid2.h"
#include "fpas/planner/cycle_planner.h"

namespace fpas::planner {

struct OracleOptions {
  SharedPlannerOptions shared;
  /// The truth's obstacles grow by this before the search. A shortest path touches the inflation
  /// at every corner, and pure pursuit cuts corners: with the 0.4 m every other planner keeps, the
  /// oracle clipped the wall world's corner. 0.7 m keeps it clear at ~1-2% extra length.
  double inflation_radius_m = 0.7;
  /// Where the preferred inflation closes a passage, the search is repeated with this (the
  /// clearance every other planner keeps, TraversabilityOptions::inflation_radius_m). With the
  /// ground truth's own 0.35 m for both, its path is exactly the reported optimal_distance_m.
  double min_inflation_radius_m = 0.4;
  /// The tight path is taken when it is shorter than this fraction of the roomy one.
  double prefer_roomy_ratio = 0.97;
  /// The path is planned again when the vehicle is farther than this from it.
  double replan_deviation_m = 2.0;
  /// A vehicle standing inside the inflation starts from the nearest free cell within this.
  double start_escape_radius_m = 1.0;

  template <class V>
  void VisitFields(V& v) {
    v.Section("shared", shared);
    VisitOwnFields(v);
  }
  template <class V>
  void VisitOwnFields(V& v) {
    v(FieldInfo{"inflation_radius_m", "the truth's obstacles grow by this before the search (m; >= min_inflation_radius_m)",
                0.0},
      inflation_radius_m);
    v(FieldInfo{"min_inflation_radius_m", "the inflation tried where the preferred one closes a passage (m)", 0.0},
      min_inflation_radius_m);
    v(FieldInfo{"prefer_roomy_ratio", "the tight path is taken when shorter than this fraction of the roomy one", 1e-3, 1.0},
      prefer_roomy_ratio);
    v(FieldInfo{"replan_deviation_m", "plan again when the vehicle is farther than this from the path (m)", 1e-3},
      replan_deviation_m);
    v(FieldInfo{"start_escape_radius_m", "a vehicle inside the inflation starts from a free cell within this (m)", 0.0},
      start_escape_radius_m);
  }
};

class OraclePlanner final : public CyclePlanner {
 public:
  /// ground_truth_obstacles: raw (not inflated) obstacle cells; copied and inflated here.
  explicit OraclePlanner(const OccupancyGrid2& ground_truth_obstacles, const OracleOptions& options = {});

  /// The truth inflated by inflation_radius_m, and by min_inflation_radius_m.
  const OccupancyGrid2& InflatedTruth() const { return inflated_; }
  const OccupancyGrid2& MinimallyInflatedTruth() const { return min_inflated_; }
  /// The whole path planned for the current goal (vehicle position at planning time first).
  const Path2& PlannedPath() const { return planned_; }
  int Plans() const { return plans_; }

 protected:
  std::optional<Path2> PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) override;
  bool PathStillUsable(const Path2& path) const override;
  bool NeedsMap() const override { return false; }

 private:
  OracleOptions options_;
  OccupancyGrid2 inflated_;
  OccupancyGrid2 min_inflated_;
  Path2 planned_;
  std::size_t progress_ = 0;  // index of the planned segment the vehicle is on
  int plans_ = 0;
};

}  // namespace fpas::planner
