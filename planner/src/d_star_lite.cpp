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
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  passable_.assign(n, 0);
  height_known_.assign(n, 0);
  caution_.assign(n, 0);
  ground_z_m_.assign(n, 0.0F);
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(n); ++i) Read(layer, i);
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  open_key_.assign(n, Key{});
  in_open_.assign(n, 0);
  open_count_ = 0;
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
  return Contains(c) && passable_[static_cast<std::size_t>(IndexOf(c))] != 0;
}

void DStarLite::Read(const ObstacleLayer& layer, std::int32_t i) {
  const CellIndex c = CellAt(i);
  const auto k = static_cast<std::size_t>(i);
  passable_[k] = layer.IsPassable(c) ? 1 : 0;
  const std::optional<double> z = layer.KnownGroundZ(c);
  height_known_[k] = z ? 1 : 0;
  caution_[k] = layer.InCaution(c) ? 1 : 0;
  ground_z_m_[k] = z ? static_cast<float>(*z) : 0.0F;
}

double DStarLite::Cost(std::int32_t a, const CellIndex& ca, int k) const {
  const CellIndex cb{ca.x + kDx[k], ca.y + kDy[k]};
  if (!Contains(cb)) return kInfinity;
  // Flat indices: b and (for a diagonal) the two corner cells lie in the window with a and b.
  const auto ua = static_cast<std::size_t>(a);
  const auto ub = static_cast<std::size_t>(a + kDx[k] + kDy[k] * width_);
  if (!passable_[ua] || !passable_[ub]) return kInfinity;
  if (height_known_[ua] && height_known_[ub] && std::abs(ground_z_m_[ua] - ground_z_m_[ub]) > max_step_m_)
    return kInfinity;
  const double factor = 1.0 + 0.5 * caution_cost_factor_ * (caution_[ua] + caution_[ub]);
  if (k >= 4) {  // no corner cutting
    if (!passable_[ua + static_cast<std::size_t>(kDx[k])] || !passable_[static_cast<std::size_t>(a + kDy[k] * width_)]) {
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

void DStarLite::Push(std::int32_t u, const Key& key) {
  const auto k = static_cast<std::size_t>(u);
  // Already queued with this very key: its entry stands (a second would only go stale). In a
  // repair most updates re-push unchanged keys; the stale entries cost a heap pop each.
  if (in_open_[k] && open_key_[k] == key) return;
  open_key_[k] = key;
  if (!in_open_[k]) ++open_count_;
  in_open_[k] = 1;
  heap_.push_back({key, u});
  std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
}

bool DStarLite::CleanTop() {
  while (!heap_.empty()) {
    const HeapEntry& top = heap_.front();
    const auto k = static_cast<std::size_t>(top.cell);
    if (in_open_[k] && open_key_[k] == top.key) return true;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
  }
  return false;
}

double DStarLite::BestSuccessor(std::int32_t u) const {
  double best = kInfinity;
  const CellIndex c = CellAt(u);
  for (int k = 0; k < 8; ++k) {
    const double cost = Cost(u, c, k);  // infinite outside the window
    if (cost < kInfinity) best = std::min(best, cost + g_[static_cast<std::size_t>(u + kDx[k] + kDy[k] * width_)]);
  }
  return best;
}

void DStarLite::UpdateVertex(std::int32_t u) {
  const auto k = static_cast<std::size_t>(u);
  if (g_[k] != rhs_[k]) {
    Push(u, CalculateKey(u));  // insert or update (the old heap entry goes stale)
  } else {
    if (in_open_[k]) --open_count_;
    in_open_[k] = 0;  // remove
  }
}

std::size_t DStarLite::Sync(const ObstacleLayer& layer, const CellIndex& lo, const CellIndex& hi) {
  if (!initialized()) return 0;
  const std::int32_t x0 = std::max(lo.x, lo_.x), y0 = std::max(lo.y, lo_.y);
  const std::int32_t x1 = std::min(hi.x, lo_.x + width_ - 1), y1 = std::min(hi.y, lo_.y + height_ - 1);
  std::vector<std::int32_t> changed;
  for (std::int32_t y = y0; y <= y1; ++y) {
    for (std::int32_t x = x0; x <= x1; ++x) {
      const std::int32_t i = IndexOf({x, y});
      const auto k = static_cast<std::size_t>(i);
      const std::uint8_t was_passable = passable_[k], was_known = height_known_[k];
      const float was_z = ground_z_m_[k];
      const std::uint8_t was_caution = caution_[k];
      Read(layer, i);
      if (passable_[k] != was_passable || height_known_[k] != was_known || ground_z_m_[k] != was_z ||
          caution_[k] != was_caution) {
        changed.push_back(i);
      }
    }
  }
  // Every move touching a changed cell, including diagonals whose corner it is, starts at the
  // cell or one of its 8 neighbours: their one-step lookahead (rhs) is recomputed from scratch.
  std::vector<std::int32_t> affected;
  for (std::int32_t i : changed) {
    const CellIndex c = CellAt(i);
    affected.push_back(i);
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{c.x + kDx[k], c.y + kDy[k]};
      if (Contains(n)) affected.push_back(IndexOf(n));
    }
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
    std::vector<std::int32_t> queued;
    for (const HeapEntry& e : heap_) {
      if (in_open_[static_cast<std::size_t>(e.cell)]) queued.push_back(e.cell);
    }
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
  while (CleanTop()) {
    const HeapEntry top = heap_.front();
    if (!(top.key < CalculateKey(start)) && rhs_[ks] <= g_[ks]) break;
    ExpandTop();
  }
  CompactHeap();
  return rhs_[ks];
}

std::size_t DStarLite::PlanAll(std::size_t max_expansions) {
  last_expansions_ = 0;
  if (!initialized()) return 0;
  if (last_start_ >= 0) throw InputError("DStarLite::PlanAll: the search already has a start (use Plan)");
  while (last_expansions_ < max_expansions && CleanTop()) ExpandTop();
  CompactHeap();
  return last_expansions_;
}

bool DStarLite::Settled() { return !CleanTop(); }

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
  const CellIndex c = CellAt(u);
  if (g_[k] > rhs_[k]) {  // overconsistent: settle
    g_[k] = rhs_[k];
    if (in_open_[k]) --open_count_;
    in_open_[k] = 0;
    for (int d = 0; d < 8; ++d) {
      const CellIndex n{c.x + kDx[d], c.y + kDy[d]};
      if (!Contains(n)) continue;
      const std::int32_t p = IndexOf(n);
      if (p == goal) continue;
      const double cost = Cost(p, n, kOpposite[d]);  // the predecessor's move onto u
      if (cost < kInfinity) {
        auto& rhs = rhs_[static_cast<std::size_t>(p)];
        rhs = std::min(rhs, cost + g_[k]);
      }
      UpdateVertex(p);
    }
  } else {  // underconsistent: raise, and let u and its predecessors look again
    g_[k] = kInfinity;
    if (u != goal) rhs_[k] = BestSuccessor(u);
    UpdateVertex(u);
    for (int d = 0; d < 8; ++d) {
      const CellIndex n{c.x + kDx[d], c.y + kDy[d]};
      if (!Contains(n)) continue;
      const std::int32_t p = IndexOf(n);
      if (p == goal) continue;
      rhs_[static_cast<std::size_t>(p)] = BestSuccessor(p);
      UpdateVertex(p);
    }
  }
}

void DStarLite::CompactHeap() {
  // Compact the heap when stale entries dominate (they cost log n each on every push).
  if (heap_.size() > 4096 &&
      heap_.size() > 8 * open_count_) {
    std::vector<HeapEntry> live;
    for (const HeapEntry& e : heap_) {
      const auto k = static_cast<std::size_t>(e.cell);
      if (in_open_[k] && open_key_[k] == e.key) live.push_back(e);
    }
    heap_ = std::move(live);
    std::make_heap(heap_.begin(), heap_.end(), std::greater<>());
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
  const std::size_t max_steps = g_.size();
  while (u != goal && path.size() <= max_steps) {
    double best = kInfinity;
    std::int32_t next = -1;
    const CellIndex c = CellAt(u);
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{c.x + kDx[k], c.y + kDy[k]};
      if (!Contains(n)) continue;
      const double cost = Cost(u, c, k);
      if (!(cost < kInfinity)) continue;
      const std::int32_t j = IndexOf(n);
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
