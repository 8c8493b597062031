#pragma once
// D* Lite (S. Koenig, M. Likhachev, "D* Lite", AAAI 2002; the optimized version, Fig. 4) on an
// 8-connected window of the 2.5D grid under the free-space assumption: a cell is passable when the
// obstacle layer says so (free or unknown, outside every confirmed obstacle's inflation;
// obstacle_layer.h), moves between known ground heights differing by more than max_step_m are
// blocked, diagonal moves may not cut the corner of an impassable cell. Costs: one cell edge, or
// sqrt(2) of it, times 1 + caution_cost_factor / 2 for each end in the layer's caution zone.
//
// The search runs backward from the goal, so when the map changes only the affected part of the
// search is repaired and the start may move between calls (the km offset). Debian packages no D*
// Lite: OMPL (libompl-dev) is sampling-based and has none, SBPL is not packaged; so it is here.
//
// The search reads a snapshot of passability, never the live layer: Sync copies the live state of
// a window in and repairs the cells that changed, so the search is always consistent with what it
// was told. The grid planner syncs the layer's window around each scan (it changes nowhere else).

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "fpas/planner/obstacle_layer.h"

namespace fpas::planner {

class DStarLite {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// A new search for `goal` inside the window of width x height cells starting at `lo`; every
  /// cell's passability is read from the layer. The goal must lie in the window.
  /// caution_cost_factor: extra cost, as a fraction, of a move between two caution cells.
  void Reset(const ObstacleLayer& layer, const CellIndex& lo, int width, int height, const CellIndex& goal,
             double caution_cost_factor = 0.0);
  bool Contains(const CellIndex& cell) const;
  bool Passable(const CellIndex& cell) const;

  /// Re-reads the cells of the window [lo, hi] (clipped to the search window) from the layer and
  /// repairs the search where their passability or ground height changed. Returns that count.
  std::size_t Sync(const ObstacleLayer& layer, const CellIndex& lo, const CellIndex& hi);

  /// Moves the start (D* Lite's km update); Sync after it computes keys for the new start. Plan
  /// calls it too.
  void MoveStart(const CellIndex& start);
  /// Brings the search up to date for a (possibly moved) start; returns the cost from start to
  /// the goal in metres (kInfinity when the goal cannot be reached, or start is outside).
  double Plan(const CellIndex& start);
  /// The cells from start to the goal along the search's costs (call after Plan; empty when
  /// unreachable).
  std::vector<CellIndex> Path(const CellIndex& start) const;
  /// The same path, cut after the first cell past the start for which go_on is false (that cell
  /// included; the start itself is not tested).
  std::vector<CellIndex> Path(const CellIndex& start, const std::function<bool(const CellIndex&)>& go_on) const;

  /// Exhaustive mode, for a search that never gets a start (no MoveStart or Plan call): runs the
  /// queue dry, so every cell's cost to the goal is exact (an incremental Dijkstra, LPA* with a
  /// zero heuristic). After a Sync only the cells whose cost changed are touched again. Returns
  /// the expansions it took. With max_expansions, it stops there and the next call goes on: the
  /// costs of the cells still queued are stale meanwhile (Settled tells).
  std::size_t PlanAll(std::size_t max_expansions = std::numeric_limits<std::size_t>::max());
  /// Nothing left queued: every cost is exact for the map the search was told about.
  bool Settled();
  /// The cost from `cell` to the goal in metres (kInfinity when walled off or outside the window);
  /// exact for every cell after PlanAll, and for the start after Plan.
  double CostToGoal(const CellIndex& cell) const;

  const CellIndex& goal() const { return goal_; }
  const CellIndex& window_lo() const { return lo_; }
  int window_width() const { return width_; }
  int window_height() const { return height_; }
  /// Vertices expanded by the last Plan or PlanAll (the work an incremental repair saves is visible here).
  std::size_t last_expansions() const { return last_expansions_; }
  bool initialized() const { return width_ > 0; }

 private:
  struct Key {
    double k1 = kInfinity;
    double k2 = kInfinity;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
    bool operator==(const Key& o) const { return k1 == o.k1 && k2 == o.k2; }
  };
  struct HeapEntry {
    Key key;
    std::int32_t cell;
    bool operator>(const HeapEntry& o) const { return o.key < key || (key == o.key && cell > o.cell); }
  };

  std::int32_t IndexOf(const CellIndex& c) const { return (c.y - lo_.y) * width_ + (c.x - lo_.x); }
  CellIndex CellAt(std::int32_t i) const { return {lo_.x + i % width_, lo_.y + i / width_}; }
  void Read(const ObstacleLayer& layer, std::int32_t i);
  /// Cost of the move from cell a (flat index a, cell ca) to its neighbour in direction k, or
  /// kInfinity (also when that neighbour lies outside the window).
  double Cost(std::int32_t a, const CellIndex& ca, int k) const;
  double Heuristic(std::int32_t a, std::int32_t b) const;
  Key CalculateKey(std::int32_t s) const;
  void UpdateVertex(std::int32_t u);
  double BestSuccessor(std::int32_t u) const;
  void Push(std::int32_t u, const Key& key);
  /// Drops stale heap entries; false when the queue is empty.
  bool CleanTop();
  /// Settles or raises the vertex at the queue's top (call after CleanTop returned true).
  void ExpandTop();
  /// Rebuilds the heap when stale entries dominate it.
  void CompactHeap();

  CellIndex lo_;
  int width_ = 0;
  int height_ = 0;
  CellIndex goal_;
  double resolution_m_ = 0.3;
  double max_step_m_ = 0.35;
  double caution_cost_factor_ = 0.0;
  // Snapshot of the map per window cell.
  std::vector<std::uint8_t> passable_;
  std::vector<std::uint8_t> height_known_;
  std::vector<std::uint8_t> caution_;
  std::vector<float> ground_z_m_;
  // Search state.
  std::vector<double> g_;
  std::vector<double> rhs_;
  std::vector<Key> open_key_;
  std::vector<std::uint8_t> in_open_;
  std::size_t open_count_ = 0;  // cells with in_open_ set (the live queue's size)
  std::vector<HeapEntry> heap_;  // binary min-heap with lazy deletion
  double km_ = 0.0;
  std::int32_t last_start_ = -1;
  std::size_t last_expansions_ = 0;
};

}  // namespace fpas::planner
