#pragma once
// The one place that knows the planners: their names, one-line descriptions, whether they need
// the world's ground truth, and how each is built from a PlannerConfig. The interface
// (planner.h) names none of them. Using the planner as a library:
//
//   #include "fpas/planner/registry.h"
//   namespace fp = fpas::planner;
//
//   fp::PlannerConfig config;                            // every planner's options, defaults
//   config.shared.map.resolution_m = 0.25;               // what all planners share
//   config.fpas.stage_dwell_m = 0.0;                     // one planner's own settings
//   fpas::SetFieldFromText(config, "--set", "far.max_edge_m", "20");  // or by key (fields.h)
//   std::unique_ptr<fp::Planner> planner = fp::MakePlanner("fpas", config);
//   // the oracle also needs prior.ground_truth_obstacles (NeedsGroundTruth("oracle") is true)
//
//   each scan:  planner->UpdateMap(scan, pose);                 // world-frame points + origin
//               fp::PlanResult r = planner->Plan(pose, goal);   // follow r.path, or the next goal
//
// The map, the global graph and the frontier sets persist across goals; just pass the next goal.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fpas/common/occupancy_grid2.h"
#include "fpas/planner/far_planner.h"
#include "fpas/planner/fpas_planner.h"
#include "fpas/planner/grid_planner.h"
#include "fpas/planner/oracle_planner.h"
#include "fpas/planner/planner.h"
#include "fpas/planner/planner_options.h"

namespace fpas::planner {

/// Every planner's options, filled by the app (CLI, run.json). The shared options are held once
/// here: MakePlanner puts `shared` into the chosen planner's options (their own `shared` members
/// are not read), so the field list has one key per setting ("shared.map.resolution_m",
/// "fpas.stage_dwell_m", "far.max_edge_m", ...).
struct PlannerConfig {
  SharedPlannerOptions shared;
  FpasOptions fpas;
  FarOptions far;
  GridPlannerOptions grid;
  OracleOptions oracle;

  /// The planners' own options, with `shared` in place.
  FpasOptions Fpas() const;
  FarOptions Far() const;
  GridPlannerOptions Grid() const;
  OracleOptions Oracle() const;

  template <class V>
  void VisitFields(V& v) {
    v.Section("shared", shared);
    OwnFieldsOf<FpasOptions> fpas_fields{fpas};
    v.Section("fpas", fpas_fields);
    OwnFieldsOf<FarOptions> far_fields{far};
    v.Section("far", far_fields);
    OwnFieldsOf<GridPlannerOptions> grid_fields{grid};
    v.Section("grid", grid_fields);
    OwnFieldsOf<OracleOptions> oracle_fields{oracle};
    v.Section("oracle", oracle_fields);
  }
};

/// What some planners need beyond their options: the oracle plans on the world's ground truth.
/// Borrowed for the MakePlanner call only (the oracle keeps its own inflated copy).
struct PlannerPrior {
  /// Raw (not inflated) obstacle cells of the vehicle's height band over the world's bounds.
  const OccupancyGrid2* ground_truth_obstacles = nullptr;
};

/// One planner of the registry (docs/baselines.md).
struct PlannerInfo {
  std::string_view name;
  std::string_view description;
  /// MakePlanner needs PlannerPrior::ground_truth_obstacles for it.
  bool needs_ground_truth = false;
  std::unique_ptr<Planner> (*make)(const PlannerConfig& config, const PlannerPrior& prior);
};

/// Every planner, in the order the docs and the bench list them.
std::span<const PlannerInfo> Planners();
std::vector<std::string> PlannerNames();
/// The planner of that name, or nullptr.
const PlannerInfo* FindPlanner(std::string_view name);
/// True for the planners MakePlanner needs prior.ground_truth_obstacles for ("oracle").
bool NeedsGroundTruth(std::string_view name);

/// The planner `name` with its options from `config`. Throws InputError for an unknown name
/// (listing the known ones), bad options, or a planner that needs ground truth without it.
std::unique_ptr<Planner> MakePlanner(std::string_view name, const PlannerConfig& config, const PlannerPrior& prior = {});

/// `options` with Alg. 1 and Alg. 3's subgoal choice exactly as the paper prints them (literal
/// beta2, no subgoal commitment, no stage dwell): what the `fpas-paper` planner runs.
FpasOptions WithPaperStageRules(FpasOptions options);

}  // namespace fpas::planner
