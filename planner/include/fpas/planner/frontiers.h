#pragma once
// Frontier detector on the 2.5D grid (paper Sec. III-A): frontier cells are free cells bordering
// unknown ones. Local frontiers are those within the sensor range, clustered into one
// representative per cluster_size_m bin; a local frontier that leaves the range is reclassified as
// global; global frontiers that become known, come back into range (they are local again) or are
// found unreachable are dropped.

#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

struct FrontierOptions {
  /// "Sensor range" of the frontier logic: the free-space clearing range (MapOptions::free_range_m,
  /// 15 m) plus a metre, so the frontier ring at the edge of the cleared disc counts as local.
  double local_radius_m = 16.0;
  /// Frontier cells are binned into squares of this size; one representative per bin (DSVP
  /// downsamples to 2.5 m in the forest). Sets the size of the sets and N_max (Eq. 7).
  double cluster_size_m = 2.0;
  /// Bins with fewer frontier cells are noise (a gap between two far rays), not a frontier.
  int min_cells_per_cluster = 3;
  /// A new global frontier closer than this to an existing one is merged into it.
  double global_merge_radius_m = 2.0;
  /// A global frontier survives while a frontier cell remains within this radius of it.
  double validate_radius_m = 1.0;
  /// A local frontier the detector no longer reports but whose cells are still frontier cells:
  /// false = it becomes global at once (its cluster thinned below min_cells_per_cluster, e.g. a
  /// gap seen from afar); true = it stays local while inside local_radius_m and becomes global
  /// only once out of range (the paper's wording), so a bin hovering at the threshold does not
  /// flip local/global, and with it Alg. 1's stage, every scan.
  bool local_until_out_of_range = false;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"local_radius_m", "frontiers within this of the vehicle are local (m)", 1e-3}, local_radius_m);
    v(FieldInfo{"cluster_size_m", "frontier cells are binned into squares of this size (m)", 1e-3}, cluster_size_m);
    v(FieldInfo{"min_cells_per_cluster", "bins with fewer frontier cells are noise", 1, 1e9}, min_cells_per_cluster);
    v(FieldInfo{"global_merge_radius_m", "a new global frontier this close to another is merged into it (m)", 0.0},
      global_merge_radius_m);
    v(FieldInfo{"validate_radius_m", "a global frontier survives while a frontier cell lies within this (m)", 0.0},
      validate_radius_m);
    v(FieldInfo{"local_until_out_of_range", "a thinned local frontier stays local until it leaves the range"},
      local_until_out_of_range);
  }
};

struct Frontier {
  Vec2 position_m = Vec2::Zero();  ///< the frontier cell nearest its cluster's mean
  double ground_z_m = 0.0;
  int cells = 0;                   ///< frontier cells in the cluster when it was detected
};

class FrontierDetector {
 public:
  explicit FrontierDetector(FrontierOptions options = {}) : options_(options) {}

  /// One detection cycle around the vehicle: recompute local frontiers, move the previous local
  /// frontiers that left the range to the global set, drop stale global frontiers.
  void Update(const TraversabilityGrid& grid, const Vec2& vehicle_m);

  const std::vector<Frontier>& Local() const { return local_; }
  const std::vector<Frontier>& Global() const { return global_; }
  /// Drops a global frontier the planner found it cannot reach.
  void DropGlobal(std::size_t index);
  /// The vehicle stood at a frontier and it is still one: the sensor has had its look, and what
  /// stays unknown there (behind a wall's face, under a ledge) is not reachable space. Frontiers
  /// within global_merge_radius_m of a visited spot are dropped and never become global again.
  void MarkVisited(const Vec2& position_m);
  const std::vector<Vec2>& Visited() const { return visited_; }
  const FrontierOptions& options() const { return options_; }

 private:
  std::vector<Frontier> DetectLocal(const TraversabilityGrid& grid, const Vec2& vehicle_m) const;
  bool StillFrontier(const TraversabilityGrid& grid, const Frontier& f) const;

  bool NearVisited(const Frontier& f) const;

  FrontierOptions options_;
  std::vector<Vec2> visited_;
  std::vector<Frontier> local_;
  std::vector<Frontier> global_;
};

}  // namespace fpas::planner
