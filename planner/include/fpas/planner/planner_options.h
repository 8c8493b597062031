#pragma once
// The options every planner shares, held by each planner's own options type (FpasOptions,
// FarOptions, GridPlannerOptions, OracleOptions) as its `shared` member, so every planner of the
// bench is fed and judged alike: the same map, goal tolerance, path spacing, commitment and
// "unreachable" rule. PlannerConfig (registry.h) holds them once for all planners.

#include <cstdint>

#include "fpas/common/fields.h"
#include "fpas/planner/occupancy_map.h"

namespace fpas::planner {

struct SharedPlannerOptions {
  MapOptions map;
  /// The vehicle is at the goal within this distance.
  double goal_tolerance_m = 1.0;
  /// Consecutive cycles without a new path before the goal is declared unreachable, counted only
  /// once the previous path is used up or blocked (30 cycles = 6 s at the 5 Hz scan rate: the map
  /// settles after a turn).
  int unreachable_after_cycles = 30;
  /// Returned paths carry waypoints at most this far apart.
  double path_spacing_m = 1.0;
  /// Commitment to the previous cycle's choice, in metres of path, so the map changing a little
  /// every cycle does not make the vehicle swerve between near-equal routes. The baselines keep
  /// the previous path while it stays usable, ends where the new one ends and is at most this
  /// much longer; FPAS's reactive stage gives the tree node it chose last cycle this bonus on Obj
  /// (metres of GoalDist). 0 = no commitment (the paper's plain argmax for FPAS).
  double path_commitment_m = 2.0;
  /// Seed of the planner's RNG (FPAS's RRT sampling; the baselines are deterministic).
  std::uint64_t seed = 1;

  template <class V>
  void VisitFields(V& v) {
    v.Section("map", map);
    v(FieldInfo{"goal_tolerance_m", "the vehicle is at the goal within this distance (m)", 1e-3}, goal_tolerance_m);
    v(FieldInfo{"unreachable_after_cycles", "cycles with no path and nothing left to follow before the goal is unreachable", 1,
                1e9},
      unreachable_after_cycles);
    v(FieldInfo{"path_spacing_m", "returned paths have waypoints at most this far apart (m)", 1e-3}, path_spacing_m);
    v(FieldInfo{"path_commitment_m", "commitment to the previous cycle's path or tree node (m; 0 = none)", 0.0},
      path_commitment_m);
    v(FieldInfo{"seed", "seed of the planner's RNG", 0.0, 1.8446744073709552e19}, seed);
  }
};

/// A planner's options without their `shared` section, as a section of its own: PlannerConfig
/// lists the shared options once for all planners.
template <class Options>
struct OwnFieldsOf {
  Options& options;
  template <class V>
  void VisitFields(V& v) {
    options.VisitOwnFields(v);
  }
};

}  // namespace fpas::planner
