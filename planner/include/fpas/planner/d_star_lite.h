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
  bool Settled() const;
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
    /// The queue's order: by key, ties by flat index (a strict total order on the queued cells,
    /// so which cell is on top never depends on the heap's layout).
    bool operator<(const HeapEntry& o) const { return key < o.key || (key == o.key && cell < o.cell); }
  };

  // The arrays hold the window with a border of one impassable cell on every side, so a move's
  // far end is always a valid index (a border cell: kInfinity) and no move checks bounds. Flat
  // indices keep the window's row-major order, the heap's tie-break among equal keys.
  std::int32_t IndexOf(const CellIndex& c) const { return (c.y - lo_.y + 1) * stride_ + (c.x - lo_.x + 1); }
  CellIndex CellAt(std::int32_t i) const { return {lo_.x + i % stride_ - 1, lo_.y + i / stride_ - 1}; }
  void Read(const ObstacleLayer& layer, const CellIndex& c, std::int32_t i);  ///< c: the cell at flat index i
  /// Cost of the move from cell a (a window cell, or a border cell: kInfinity) to its neighbour
  /// in direction k, or kInfinity (also when that neighbour is a border cell).
  double Cost(std::int32_t a, int k) const;
  double Heuristic(std::int32_t a, std::int32_t b) const;
  Key CalculateKey(std::int32_t s) const;
  void UpdateVertex(std::int32_t u);
  double BestSuccessor(std::int32_t u) const;
  bool Queued(std::int32_t u) const { return heap_position_[static_cast<std::size_t>(u)] >= 0; }
  /// Queues u with this key, or gives a queued u this key.
  void Push(std::int32_t u, const Key& key);
  /// Takes u off the queue (if queued).
  void Remove(std::int32_t u);
  /// Restore the heap order around the entry at a heap position; return where it ended up.
  std::size_t SiftUp(std::size_t position);
  void SiftDown(std::size_t position);
  /// Puts an entry at a heap position, keeping heap_position_ in step.
  void Place(std::size_t position, const HeapEntry& entry);
  /// Settles or raises the vertex at the queue's top (call when the queue is not empty).
  void ExpandTop();

  CellIndex lo_;
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;                         // width_ + 2: a row of the padded arrays
  std::int32_t neighbour_offset_[8] = {};  // flat-index step to the neighbour in direction k
  CellIndex goal_;
  double resolution_m_ = 0.3;
  double max_step_m_ = 0.35;
  double caution_cost_factor_ = 0.0;
  // Snapshot of the map per cell of the padded window (a move reads both ends' together).
  struct CellSnapshot {
    float ground_z_m = 0.0F;
    std::uint8_t passable = 0;
    std::uint8_t height_known = 0;
    std::uint8_t caution = 0;
    bool operator==(const CellSnapshot&) const = default;
  };
  std::vector<CellSnapshot> cells_;
  // Search state.
  std::vector<double> g_;
  std::vector<double> rhs_;
  // The queue: a 4-ary min-heap holding each queued cell once, its key updated in place (a lazy
  // heap's stale entries cost a pop each). std's heap algorithms and Debian's Boost have no
  // decrease- and increase-key on an indexed heap (boost::d_ary_heap_indirect only decreases).
  std::vector<HeapEntry> heap_;
  std::vector<std::int32_t> heap_position_;  // per cell: its index in heap_, or -1 when not queued
  double km_ = 0.0;
  std::int32_t last_start_ = -1;
  std::size_t last_expansions_ = 0;
  // Sync's work lists, kept between calls (a cycle's Sync would otherwise allocate them anew).
  std::vector<std::int32_t> changed_scratch_;
  std::vector<std::int32_t> affected_scratch_;
};

}  // namespace fpas::planner
