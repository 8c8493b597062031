#include "fpas/planner/d_star_lite.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "fpas/common/error.h"

namespace fpas::planner {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr int kOpposite[8] = {1, 0, 3, 2, 7, 6, 5, 4};
const double kSqrt2 = std::sqrt(2.0);
}  // namespace

void DStarLite::Reset(const ObstacleLayer& layer, const CellIndex& lo, int width, int height, const CellIndex& goal,
                      double caution_cost_factor) {
  if (width <= 0 || height <= 0) throw InputError("DStarLite: the window must have cells");
  if (!(caution_cost_factor >= 0.0)) throw InputError("DStarLite: caution_cost_factor must be >= 0");
  caution_cost_factor_ = caution_cost_factor;
  lo_ = lo;
  width_ = width;
  height_ = height;
  if (!Contains(goal)) throw InputError("DStarLite: the goal lies outside the search window");
  goal_ = goal;
  resolution_m_ = layer.grid().resolution_m();
  max_step_m_ = layer.grid().options().max_step_m;
  stride_ = width + 2;
  for (int k = 0; k < 8; ++k) neighbour_offset_[k] = kDx[k] + kDy[k] * stride_;
  const auto n = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height + 2);
  cells_.assign(n, CellSnapshot{});  // the border stays impassable
  for (std::int32_t y = lo.y; y < lo.y + height; ++y) {
    for (std::int32_t x = lo.x; x < lo.x + width; ++x) Read(layer, {x, y}, IndexOf({x, y}));
  }
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  heap_position_.assign(n, -1);
  heap_.clear();
  km_ = 0.0;
  last_start_ = -1;
  const std::int32_t gi = IndexOf(goal);
  rhs_[static_cast<std::size_t>(gi)] = 0.0;
  Push(gi, Key{0.0, 0.0});  // the heuristic part is added when a start is known (km = 0)
}

bool DStarLite::Contains(const CellIndex& c) const {
  return c.x >= lo_.x && c.y >= lo_.y && c.x < lo_.x + width_ && c.y < lo_.y + height_;
}

bool DStarLite::Passable(const CellIndex& c) const {
  return Contains(c) && cells_[static_cast<std::size_t>(IndexOf(c))].passable != 0;
}

void DStarLite::Read(const ObstacleLayer& layer, const CellIndex& c, std::int32_t i) {
  CellSnapshot& cell = cells_[static_cast<std::size_t>(i)];
  const ObstacleLayer::CellView view = layer.View(c);
  cell.passable = view.passable ? 1 : 0;
  const std::optional<double>& z = view.known_ground_z_m;
  cell.height_known = z ? 1 : 0;
  cell.caution = view.caution ? 1 : 0;
  cell.ground_z_m = z ? static_cast<float>(*z) : 0.0F;
}

double DStarLite::Cost(std::int32_t a, int k) const {
  const CellSnapshot& ca = cells_[static_cast<std::size_t>(a)];
  if (!ca.passable) return kInfinity;  // first: a border cell's neighbours may lie outside the arrays
  // b and (for a diagonal) the two corner cells are window or border cells, as a is a window cell.
  const CellSnapshot& cb = cells_[static_cast<std::size_t>(a + neighbour_offset_[k])];
  if (!cb.passable) return kInfinity;
  if (ca.height_known && cb.height_known && std::abs(ca.ground_z_m - cb.ground_z_m) > max_step_m_) return kInfinity;
  const double factor = 1.0 + 0.5 * caution_cost_factor_ * (ca.caution + cb.caution);
  if (k >= 4) {  // no corner cutting
    if (!cells_[static_cast<std::size_t>(a + kDx[k])].passable ||
        !cells_[static_cast<std::size_t>(a + kDy[k] * stride_)].passable) {
      return kInfinity;
    }
    return factor * resolution_m_ * kSqrt2;
  }
  return factor * resolution_m_;
}

double DStarLite::Heuristic(std::int32_t a, std::int32_t b) const {
  // Octile distance: the exact cost on an empty 8-connected grid, so admissible and consistent.
  // Shrunk by a millionth: with the exact value, keys tie in open space and a rounding error of
  // one ulp (in km's running sum) can order a node that must be expanded after the start, which
  // ends the search early with a stale cost. The margin is far above any rounding error.
  const CellIndex ca = CellAt(a), cb = CellAt(b);
  const double dx = std::abs(ca.x - cb.x), dy = std::abs(ca.y - cb.y);
  return (1.0 - 1e-6) * resolution_m_ * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
}

DStarLite::Key DStarLite::CalculateKey(std::int32_t s) const {
  const auto k = static_cast<std::size_t>(s);
  const double m = std::min(g_[k], rhs_[k]);
  const double h = last_start_ >= 0 ? Heuristic(last_start_, s) : 0.0;
  return {m + h + km_, m};
}

namespace {
constexpr std::size_t kHeapArity = 4;  // shallower than binary; the children share a cache line or two
}  // namespace

void DStarLite::Place(std::size_t position, const HeapEntry& entry) {
  heap_[position] = entry;
  heap_position_[static_cast<std::size_t>(entry.cell)] = static_cast<std::int32_t>(position);
}

std::size_t DStarLite::SiftUp(std::size_t position) {
  const HeapEntry entry = heap_[position];
  while (position > 0) {
    const std::size_t parent = (position - 1) / kHeapArity;
    if (!(entry < heap_[parent])) break;
    Place(position, heap_[parent]);
    position = parent;
  }
  Place(position, entry);
  return position;
}

void DStarLite::SiftDown(std::size_t position) {
  const HeapEntry entry = heap_[position];
  const std::size_t size = heap_.size();
  for (;;) {
    const std::size_t first_child = position * kHeapArity + 1;
    if (first_child >= size) break;
    std::size_t best = first_child;
    const std::size_t last_child = std::min(first_child + kHeapArity, size);
    for (std::size_t c = first_child + 1; c < last_child; ++c) {
      if (heap_[c] < heap_[best]) best = c;
    }
    if (!(heap_[best] < entry)) break;
    Place(position, heap_[best]);
    position = best;
  }
  Place(position, entry);
}

void DStarLite::Push(std::int32_t u, const Key& key) {
  const std::int32_t position = heap_position_[static_cast<std::size_t>(u)];
  if (position < 0) {
    heap_.push_back({key, u});
    SiftUp(heap_.size() - 1);
    return;
  }
  const auto p = static_cast<std::size_t>(position);
  if (heap_[p].key == key) return;
  heap_[p].key = key;
  if (SiftUp(p) == p) SiftDown(p);
}

void DStarLite::Remove(std::int32_t u) {
  const std::int32_t position = heap_position_[static_cast<std::size_t>(u)];
  if (position < 0) return;
  heap_position_[static_cast<std::size_t>(u)] = -1;
  const HeapEntry last = heap_.back();
  heap_.pop_back();
  const auto p = static_cast<std::size_t>(position);
  if (p == heap_.size()) return;  // u was the last entry
  Place(p, last);
  if (SiftUp(p) == p) SiftDown(p);
}

double DStarLite::BestSuccessor(std::int32_t u) const {
  double best = kInfinity;
  if (!cells_[static_cast<std::size_t>(u)].passable) return best;  // every move costs kInfinity
  for (int k = 0; k < 8; ++k) {
    const double cost = Cost(u, k);  // infinite onto the border
    if (cost < kInfinity) best = std::min(best, cost + g_[static_cast<std::size_t>(u + neighbour_offset_[k])]);
  }
  return best;
}

void DStarLite::UpdateVertex(std::int32_t u) {
  const auto k = static_cast<std::size_t>(u);
  if (g_[k] != rhs_[k]) {
    Push(u, CalculateKey(u));  // insert or update
  } else {
    Remove(u);
  }
}

std::size_t DStarLite::Sync(const ObstacleLayer& layer, const CellIndex& lo, const CellIndex& hi) {
  if (!initialized()) return 0;
  const std::int32_t x0 = std::max(lo.x, lo_.x), y0 = std::max(lo.y, lo_.y);
  const std::int32_t x1 = std::min(hi.x, lo_.x + width_ - 1), y1 = std::min(hi.y, lo_.y + height_ - 1);
  std::vector<std::int32_t>& changed = changed_scratch_;
  changed.clear();
  for (std::int32_t y = y0; y <= y1; ++y) {
    for (std::int32_t x = x0; x <= x1; ++x) {
      const std::int32_t i = IndexOf({x, y});
      const CellSnapshot was = cells_[static_cast<std::size_t>(i)];
      Read(layer, {x, y}, i);
      if (!(cells_[static_cast<std::size_t>(i)] == was)) changed.push_back(i);
    }
  }
  // Every move touching a changed cell, including diagonals whose corner it is, starts at the
  // cell or one of its 8 neighbours: their one-step lookahead (rhs) is recomputed from scratch.
  std::vector<std::int32_t>& affected = affected_scratch_;
  affected.clear();
  for (std::int32_t i : changed) {
    affected.push_back(i);
    for (int k = 0; k < 8; ++k) affected.push_back(i + neighbour_offset_[k]);  // border cells: no-ops below
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  const std::int32_t goal = IndexOf(goal_);
  for (std::int32_t u : affected) {
    if (u != goal) rhs_[static_cast<std::size_t>(u)] = BestSuccessor(u);
    UpdateVertex(u);
  }
  return changed.size();
}

void DStarLite::MoveStart(const CellIndex& start_cell) {
  if (!initialized() || !Contains(start_cell)) return;
  const std::int32_t start = IndexOf(start_cell);
  if (last_start_ < 0) {
    last_start_ = start;
    // The goal's key was pushed without a heuristic; give it (and anything queued) proper keys.
    std::vector<std::int32_t> queued;  // first: each Push reorders the heap
    for (const HeapEntry& e : heap_) queued.push_back(e.cell);
    for (std::int32_t u : queued) Push(u, CalculateKey(u));
  } else if (start != last_start_) {
    km_ += Heuristic(last_start_, start);
    last_start_ = start;
  }
}

double DStarLite::Plan(const CellIndex& start_cell) {
  last_expansions_ = 0;
  if (!initialized() || !Contains(start_cell)) return kInfinity;
  MoveStart(start_cell);
  const std::int32_t start = IndexOf(start_cell);
  const auto ks = static_cast<std::size_t>(start);
  while (!heap_.empty()) {
    const HeapEntry top = heap_.front();
    if (!(top.key < CalculateKey(start)) && rhs_[ks] <= g_[ks]) break;
    ExpandTop();
  }
  return rhs_[ks];
}

std::size_t DStarLite::PlanAll(std::size_t max_expansions) {
  last_expansions_ = 0;
  if (!initialized()) return 0;
  if (last_start_ >= 0) throw InputError("DStarLite::PlanAll: the search already has a start (use Plan)");
  while (last_expansions_ < max_expansions && !heap_.empty()) ExpandTop();
  return last_expansions_;
}

bool DStarLite::Settled() const { return heap_.empty(); }

double DStarLite::CostToGoal(const CellIndex& cell) const {
  if (!initialized() || !Contains(cell)) return kInfinity;
  const auto k = static_cast<std::size_t>(IndexOf(cell));
  return std::min(g_[k], rhs_[k]);
}

// One step of ComputeShortestPath: the queue's top vertex is settled (overconsistent) or raised
// (underconsistent), and its predecessors' lookahead updated.
void DStarLite::ExpandTop() {
  const HeapEntry top = heap_.front();
  const std::int32_t goal = IndexOf(goal_);
  const std::int32_t u = top.cell;
  const auto k = static_cast<std::size_t>(u);
  const Key new_key = CalculateKey(u);
  ++last_expansions_;
  if (top.key < new_key) {
    Push(u, new_key);
    return;
  }
  // A border neighbour p is never queued and keeps g = rhs = kInfinity (its moves cost kInfinity):
  // the updates below leave it as it is.
  if (g_[k] > rhs_[k]) {  // overconsistent: settle
    g_[k] = rhs_[k];
    Remove(u);
    for (int d = 0; d < 8; ++d) {
      const std::int32_t p = u + neighbour_offset_[d];
      if (p == goal) continue;
      const double cost = Cost(p, kOpposite[d]);  // the predecessor's move onto u
      if (cost < kInfinity) {
        auto& rhs = rhs_[static_cast<std::size_t>(p)];
        rhs = std::min(rhs, cost + g_[k]);
      }
      UpdateVertex(p);
    }
  } else {  // underconsistent: raise, and let u and its predecessors look again
    const double g_old = g_[k];
    g_[k] = kInfinity;
    if (u != goal) rhs_[k] = BestSuccessor(u);
    UpdateVertex(u);
    for (int d = 0; d < 8; ++d) {
      const std::int32_t p = u + neighbour_offset_[d];
      if (p == goal) continue;
      // Every rhs is exactly the least move cost + g over its cell's moves (each update keeps it
      // so), so only a predecessor whose least went through u can change (Fig. 4's test); the
      // others would recompute the very same value.
      auto& rhs = rhs_[static_cast<std::size_t>(p)];
      if (rhs == Cost(p, kOpposite[d]) + g_old) rhs = BestSuccessor(p);
      UpdateVertex(p);
    }
  }
}

std::vector<CellIndex> DStarLite::Path(const CellIndex& start_cell) const {
  return Path(start_cell, [](const CellIndex&) { return true; });
}

std::vector<CellIndex> DStarLite::Path(const CellIndex& start_cell, const std::function<bool(const CellIndex&)>& go_on) const {
  std::vector<CellIndex> path;
  if (!initialized() || !Contains(start_cell)) return path;
  std::int32_t u = IndexOf(start_cell);
  if (!(rhs_[static_cast<std::size_t>(u)] < kInfinity)) return path;
  const std::int32_t goal = IndexOf(goal_);
  path.push_back(start_cell);
  const std::size_t max_steps = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  while (u != goal && path.size() <= max_steps) {
    double best = kInfinity;
    std::int32_t next = -1;
    for (int k = 0; k < 8; ++k) {
      const double cost = Cost(u, k);  // infinite onto the border
      if (!(cost < kInfinity)) continue;
      const std::int32_t j = u + neighbour_offset_[k];
      const double total = cost + g_[static_cast<std::size_t>(j)];
      if (total < best) best = total, next = j;
    }
    if (next < 0 || !(best < kInfinity)) return {};
    u = next;
    path.push_back(CellAt(u));
    if (!go_on(path.back())) return path;  // the caller needs no more of it
  }
  if (u != goal) return {};
  return path;
}

}  // namespace fpas::planner
