#include "fpas/planner/frontiers.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fpas::planner {

std::vector<Frontier> FrontierDetector::DetectLocal(const TraversabilityGrid& grid, const Vec2& vehicle_m) const {
  const double r = options_.local_radius_m;
  const CellIndex lo = grid.IndexOf(vehicle_m - Vec2::Constant(r));
  const CellIndex hi = grid.IndexOf(vehicle_m + Vec2::Constant(r));
  // Frontier cells tagged with their cluster bin, then stably sorted by bin: the clusters come
  // out in bin order, each cell list in scan order (deterministic; an ordered map of vectors did
  // the same with an allocation per bin).
  struct Tagged {
    std::pair<int, int> bin;
    CellIndex cell;
  };
  std::vector<Tagged> tagged;
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      const Vec2 p = grid.CenterOf(c);
      if ((p - vehicle_m).squaredNorm() > r * r) continue;
      if (!grid.IsFrontierCell(c)) continue;
      tagged.push_back({{static_cast<int>(std::floor(p.x() / options_.cluster_size_m)),
                         static_cast<int>(std::floor(p.y() / options_.cluster_size_m))},
                        c});
    }
  }
  std::stable_sort(tagged.begin(), tagged.end(), [](const Tagged& a, const Tagged& b) { return a.bin < b.bin; });
  std::vector<Frontier> out;
  std::vector<CellIndex> cells;
  for (std::size_t begin = 0; begin < tagged.size();) {
    std::size_t end = begin;
    cells.clear();
    while (end < tagged.size() && tagged[end].bin == tagged[begin].bin) cells.push_back(tagged[end++].cell);
    begin = end;
    if (static_cast<int>(cells.size()) < options_.min_cells_per_cluster) continue;
    Vec2 mean = Vec2::Zero();
    for (const CellIndex& c : cells) mean += grid.CenterOf(c);
    mean /= static_cast<double>(cells.size());
    const CellIndex* best = &cells.front();
    for (const CellIndex& c : cells) {
      if ((grid.CenterOf(c) - mean).squaredNorm() < (grid.CenterOf(*best) - mean).squaredNorm()) best = &c;
    }
    out.push_back({grid.CenterOf(*best), grid.Cell(*best).ground_z_m, static_cast<int>(cells.size())});
  }
  return out;
}

bool FrontierDetector::StillFrontier(const TraversabilityGrid& grid, const Frontier& f) const {
  const double r = options_.validate_radius_m;
  const CellIndex lo = grid.IndexOf(f.position_m - Vec2::Constant(r));
  const CellIndex hi = grid.IndexOf(f.position_m + Vec2::Constant(r));
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      if ((grid.CenterOf({x, y}) - f.position_m).squaredNorm() > r * r) continue;
      if (grid.IsFrontierCell({x, y})) return true;
    }
  }
  return false;
}

void FrontierDetector::Update(const TraversabilityGrid& grid, const Vec2& vehicle_m) {
  std::vector<Frontier> detected = DetectLocal(grid, vehicle_m);
  auto covered = [&](const Frontier& f, const std::vector<Frontier>& set) {
    for (const Frontier& g : set) {
      if ((g.position_m - f.position_m).norm() < options_.global_merge_radius_m) return true;
    }
    return false;
  };
  // A previous local frontier the local detector no longer reports, but whose cells are still
  // frontier cells, becomes global (FrontierOptions::local_until_out_of_range: only once it has
  // left the sensor range). Merged when redundant.
  for (const Frontier& f : local_) {
    if (covered(f, detected) || !StillFrontier(grid, f) || NearVisited(f)) continue;
    if (options_.local_until_out_of_range && (f.position_m - vehicle_m).norm() <= options_.local_radius_m) {
      detected.push_back(f);
    } else if (!covered(f, global_)) {
      global_.push_back(f);
    }
  }
  // Global frontiers the local detector reports again are its business again; stale ones go.
  std::vector<Frontier> kept;
  kept.reserve(global_.size());
  for (const Frontier& g : global_) {
    if (!covered(g, detected) && StillFrontier(grid, g)) kept.push_back(g);
  }
  global_ = std::move(kept);
  local_ = std::move(detected);
}

void FrontierDetector::DropGlobal(std::size_t index) {
  if (index < global_.size()) global_.erase(global_.begin() + static_cast<std::ptrdiff_t>(index));
}

bool FrontierDetector::NearVisited(const Frontier& f) const {
  for (const Vec2& v : visited_) {
    if ((f.position_m - v).norm() < options_.global_merge_radius_m) return true;
  }
  return false;
}

void FrontierDetector::MarkVisited(const Vec2& position_m) {
  visited_.push_back(position_m);
  std::erase_if(global_, [&](const Frontier& g) { return NearVisited(g); });
}

}  // namespace fpas::planner
