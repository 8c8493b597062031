#pragma once
// Information gain of a viewpoint (paper Eq. 1's Gain(n)): the unknown space newly perceivable
// from n, counted on the 2.5D grid as unknown cells (voxel columns of the height band) within
// radius_m that are visible from n: 2D rays from n stop at obstacle cells, unknown cells do not
// block (DSVP's rule). Cheap enough to evaluate for every tree node every cycle (~2.5 us per node, docs/performance.md).

#include <cstdint>
#include <vector>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/planner/traversability_grid.h"

namespace fpas::planner {

struct GainOptions {
  /// DSVP's gain radius.
  double radius_m = 5.0;
  /// Rays cast from the node; 48 keeps the gap between rays at 5 m (0.65 m) near two cells.
  int rays = 48;
  /// Below this count the gain is 0 (DSVP: 5-10 voxels), so scraps of unknown space left between
  /// rays do not make a path "informative".
  int min_gain_cells = 10;

  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"radius_m", "unknown cells within this of a node count as its gain (m)", 1e-3}, radius_m);
    v(FieldInfo{"rays", "rays cast from the node", 1, 1e6}, rays);
    v(FieldInfo{"min_gain_cells", "below this count the gain is 0", 0, 1e9}, min_gain_cells);
  }
};

class GainEvaluator {
 public:
  explicit GainEvaluator(GainOptions options = {}) : options_(options) {}
  /// Visible unknown cells around p (0 when below min_gain_cells).
  int Gain(const TraversabilityGrid& grid, const Vec2& p_world);
  const GainOptions& options() const { return options_; }

 private:
  void Precompute(double resolution_m);

  GainOptions options_;
  double precomputed_for_resolution_m_ = 0.0;
  int half_ = 0;  // the neighbourhood is (2 half + 1)^2 cells around the node's cell
  /// A cell a ray crosses: its offset from the node's cell and its index in the stamp tables.
  struct RayCell {
    int index = 0;
    int dx = 0;
    int dy = 0;
  };
  // Per ray, the distinct cells it crosses (nearest first).
  std::vector<std::vector<RayCell>> ray_cells_;
  // Per neighbourhood cell: the stamp of the node that last looked it up, and its state then.
  // Each cell is read from the grid and counted once per node, however many rays cross it.
  std::vector<std::uint32_t> stamps_;
  std::vector<CellState> states_;
  std::uint32_t stamp_ = 0;
};

}  // namespace fpas::planner
