#include "fpas/planner/far_planner.h"

#include <algorithm>
#include <cmath>

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"
#include "fpas/planner/path_tools.h"

namespace fpas::planner {

namespace {

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (a + ProjectOntoSegment(p, a, b) * (b - a) - p).norm();
}

}  // namespace

FarPlanner::FarPlanner(const FarOptions& options)
    : CyclePlanner(options.shared, "far", /*free_space_view=*/true, options.caution_radius_m), options_(options) {
  if (!(options.contours.window_half_width_m > 1.0) || !(options.match_radius_m > 0.0) || options.confirm_votes < 1 ||
      options.forget_after_misses < 1 || !(options.max_edge_m > 0.0) || options.recheck_blocked_every_cycles < 1) {
    throw InputError("FarOptions: need window_half_width_m > 1, match_radius_m > 0, max_edge_m > 0 and counts >= 1");
  }
  // Contours run through obstacle-cell centres: half a cell to the obstacle's edge, then the
  // inflation every edge check keeps, then the margin.
  clearance_m_ = 0.5 * options.shared.map.resolution_m + options.shared.map.traversability.inflation_radius_m + options.node_margin_m;
}

void FarPlanner::Kill(int node) {
  const auto i = static_cast<std::size_t>(node);
  if (!live_[i]) return;
  live_[i] = false;
  --live_nodes_;
  const std::vector<Graph::Edge> edges = graph_.Neighbours(node);
  for (const Graph::Edge& e : edges) graph_.RemoveEdge(node, e.to);
}

std::int64_t FarPlanner::ChangeTileKey(const Vec2& p) const {
  const auto tx = static_cast<std::int64_t>(std::floor(p.x() / kChangeTileM));
  const auto ty = static_cast<std::int64_t>(std::floor(p.y() / kChangeTileM));
  return (tx << 32) ^ (ty & 0xFFFFFFFF);
}

bool FarPlanner::CrossesChange(const Vec2& a, const Vec2& b) const {
  // Samples a quarter tile apart cannot skip a tile the segment crosses for more than a quarter
  // tile; the changed tiles are dilated by one, so a brush past a corner is caught too.
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * kChangeTileM))));
  for (int i = 0; i <= steps; ++i) {
    if (changed_tiles_.count(ChangeTileKey(a + (b - a) * (static_cast<double>(i) / steps))) != 0) return true;
  }
  return false;
}

void FarPlanner::RefreshEdges(int node, bool only_changed) {
  if (only_changed && changed_tiles_.empty()) return;
  const Vec2 p = graph_.Node(node).head<2>();
  for (int other : graph_.NodesWithin(p, options_.max_edge_m)) {
    if (other == node || !live_[static_cast<std::size_t>(other)]) continue;
    const Vec2 q = graph_.Node(other).head<2>();
    if (only_changed && !CrossesChange(p, q)) continue;
    if (Visible(p, q)) {
      graph_.AddEdge(node, other, (q - p).norm());
    } else {
      graph_.RemoveEdge(node, other);
    }
  }
}

void FarPlanner::UpdateGraph(const Vec2& vehicle_m) {
  ++cycle_;
  const TraversabilityGrid& grid = map_.Grid();
  const ObstacleLayer& layer = Layer();
  const ContourExtraction extraction = ExtractObstaclePolygons(layer, vehicle_m, options_.contours);
  UpdateSolid(extraction);
  const std::vector<Vec2> candidates = NodeCandidates(extraction.polygons, clearance_m_, options_.contours);

  // Match this cycle's corners to the nodes and pending corners of earlier cycles.
  std::vector<bool> matched(graph_.NodeCount(), false);
  std::vector<bool> pending_matched(pending_.size(), false);
  for (const Vec2& c : candidates) {
    if (!layer.IsPassable(grid.IndexOf(c))) continue;  // inside another obstacle's inflation
    bool found = false;
    for (int n : graph_.NodesWithin(c, options_.match_radius_m)) {
      if (live_[static_cast<std::size_t>(n)]) {
        matched[static_cast<std::size_t>(n)] = true;
        found = true;
        break;
      }
    }
    if (found) continue;
    int best = -1;
    double best_d = options_.match_radius_m;
    for (std::size_t j = 0; j < pending_.size(); ++j) {
      const double d = (pending_[j].Mean() - c).norm();
      if (d < best_d) best_d = d, best = static_cast<int>(j);
    }
    if (best < 0) {
      pending_.push_back({c, 1, 0});
      pending_matched.push_back(true);
    } else if (!pending_matched[static_cast<std::size_t>(best)]) {  // one vote per cycle
      pending_[static_cast<std::size_t>(best)].sum_m += c;
      ++pending_[static_cast<std::size_t>(best)].votes;
      pending_matched[static_cast<std::size_t>(best)] = true;
    }
  }

  // Only inside the contour window is "not a corner this cycle" evidence (beyond it, unseen).
  const double view_m = options_.contours.window_half_width_m - 1.0;
  auto in_view = [&](const Vec2& p) { return (p - vehicle_m).cwiseAbs().maxCoeff() < view_m; };

  // Pending corners: confirmed after enough votes, dropped after enough misses.
  std::vector<int> confirmed;
  std::vector<Pending> kept;
  for (std::size_t j = 0; j < pending_.size(); ++j) {
    Pending& p = pending_[j];
    if (!pending_matched[j] && in_view(p.Mean())) ++p.misses;
    if (pending_matched[j]) p.misses = 0;
    if (p.votes >= options_.confirm_votes) {
      const Vec2 m = p.Mean();
      bool near_live = false;
      for (int n : graph_.NodesWithin(m, options_.match_radius_m))
        near_live = near_live || live_[static_cast<std::size_t>(n)];
      if (!near_live && layer.IsPassable(grid.IndexOf(m))) {
        const double z = grid.CellAt(m).state == CellState::kUnknown ? map_.ReferenceGroundZ() : grid.GroundZ(m);
        confirmed.push_back(graph_.AddNode(Vec3(m.x(), m.y(), z)));
        live_.push_back(true);
        misses_.push_back(0);
        goal_visible_.push_back(false);
        matched.push_back(true);
        ++live_nodes_;
      }
      continue;
    }
    if (p.misses < options_.forget_after_misses) kept.push_back(p);
  }
  pending_ = std::move(kept);

  // Nodes in view: forgotten when they stop being corners or their cell is no longer usable.
  std::vector<int> in_view_nodes;
  for (int n = 0; n < static_cast<int>(graph_.NodeCount()); ++n) {
    const auto i = static_cast<std::size_t>(n);
    if (!live_[i]) continue;
    const Vec2 p = graph_.Node(n).head<2>();
    if (!in_view(p)) continue;
    misses_[i] = matched[i] ? 0 : misses_[i] + 1;
    if (misses_[i] >= options_.forget_after_misses || !layer.IsPassable(grid.IndexOf(p))) {
      Kill(n);
      continue;
    }
    in_view_nodes.push_back(n);
  }
  // New nodes try every pair; the other nodes in view re-check the pairs (edges or not) whose line
  // crosses a tile whose obstacles changed this cycle: nothing else can have changed FAR's
  // visibility (ground heights aside: a path's edges are checked again when it is used).
  for (int n : confirmed) RefreshEdges(n, false);
  for (int n : in_view_nodes) {
    if (std::find(confirmed.begin(), confirmed.end(), n) == confirmed.end()) RefreshEdges(n, true);
  }
}

std::optional<Path2> FarPlanner::PlanPath(const Vec2& vehicle_m, const Vec2& goal_m, bool new_goal) {
  const TraversabilityGrid& grid = map_.Grid();
  const ObstacleLayer& layer = Layer();
  Stopwatch watch;
  UpdateGraph(vehicle_m);
  diagnostics_.phase_ms.graph = watch.ElapsedMilliseconds();

  // The goal, or where the vehicle may stand nearest to it within the tolerance.
  const auto passable = [&](const CellIndex& c) { return layer.IsPassable(c); };
  const std::optional<Vec2> target = NearestAcceptedPoint(grid, goal_m, shared_options().goal_tolerance_m, passable);
  std::optional<Path2> result;
  if (target) {
    // Which nodes see the goal: all of them for a new target, else those whose line passes
    // where the map may have changed (within the sensor's reach of the vehicle).
    const bool retarget = new_goal || !(*target - goal_m_).isZero(1e-9);
    goal_m_ = *target;
    if (new_goal) {
      attempt_node_ = -1;
      attempted_.clear();
    }
    const double changed_within_m = shared_options().map.hit_range_m + 1.0;
    for (int n = 0; n < static_cast<int>(graph_.NodeCount()); ++n) {
      const auto i = static_cast<std::size_t>(n);
      if (!live_[i]) continue;
      const Vec2 p = graph_.Node(n).head<2>();
      if (retarget || DistanceToSegment(vehicle_m, p, goal_m_) < changed_within_m)
        goal_visible_[i] = Visible(p, goal_m_);
    }
    if (layer.SegmentPassable(vehicle_m, goal_m_, true)) {
      result = Path2{vehicle_m, goal_m_};
    } else {
      result = SearchGraph(vehicle_m, false);
      // Nothing: edges away from the vehicle may have been dropped while a path used them, and
      // pairs out of view are not re-checked. Once a second, re-check everything within reach.
      if (!result && cycle_ >= last_full_refresh_ + static_cast<std::size_t>(options_.recheck_blocked_every_cycles)) {
        last_full_refresh_ = cycle_;
        for (int n : graph_.NodesWithin(vehicle_m, options_.max_edge_m)) {
          if (live_[static_cast<std::size_t>(n)]) RefreshEdges(n, false);
        }
        for (int n = 0; n < static_cast<int>(graph_.NodeCount()); ++n) {
          if (live_[static_cast<std::size_t>(n)])
            goal_visible_[static_cast<std::size_t>(n)] = Visible(graph_.Node(n).head<2>(), goal_m_);
        }
        result = SearchGraph(vehicle_m, false);
      }
      // Still nothing: attempt the node nearest the goal (FAR's attemptable navigation; FAR itself
      // gives up here, its issue #10). One node at a time, kept until reached (else the vehicle
      // swings between two near-equal attempts); a reached one is not attempted again for this
      // goal. Unreachable only when no node is left to attempt.
      if (result) {
        attempt_node_ = -1;
      } else {
        if (attempt_node_ >= 0 &&
            (!live_[static_cast<std::size_t>(attempt_node_)] ||
             (graph_.Node(attempt_node_).head<2>() - vehicle_m).norm() < options_.safe_horizon_m)) {
          attempted_.insert(attempt_node_);
          attempt_node_ = -1;
        }
        if (attempt_node_ >= 0) result = SearchGraph(vehicle_m, true);
        if (!result && attempt_node_ >= 0) {  // the kept attempt is cut off: choose another
          attempted_.insert(attempt_node_);
          attempt_node_ = -1;
        }
        if (!result) result = SearchGraph(vehicle_m, true);
      }
    }
  }
  if (result) result = LocalRefine(*result);
  FillGraphDiagnostics();
  return result;
}

Path2 FarPlanner::LocalRefine(const Path2& path) {
  const ObstacleLayer& layer = Layer();
  const TraversabilityGrid& grid = map_.Grid();
  // The first waypoint at least local_horizon_m along (or the last one).
  std::size_t k = 1;
  for (double along = (path[1] - path[0]).norm(); k + 1 < path.size() && along < options_.local_horizon_m; ++k) {
    along += (path[k + 1] - path[k]).norm();
  }
  const auto passable = [&](const CellIndex& c) { return layer.IsPassable(c); };
  const std::optional<Vec2> start = NearestAcceptedPoint(grid, path.front(), 1.0, passable);
  if (!start || !layer.IsPassable(grid.IndexOf(path[k]))) return path;
  const Vec2 margin = Vec2::Constant(3.0);
  const CellIndex lo = grid.IndexOf(start->cwiseMin(path[k]) - margin);
  const CellIndex hi = grid.IndexOf(start->cwiseMax(path[k]) + margin);
  local_.Reset(layer, lo, hi.x - lo.x + 1, hi.y - lo.y + 1, grid.IndexOf(path[k]), options_.caution_cost_factor);
  if (!(local_.Plan(grid.IndexOf(*start)) < DStarLite::kInfinity)) return path;
  const std::vector<CellIndex> cells = local_.Path(grid.IndexOf(*start));
  if (cells.empty()) return path;
  Path2 local{path.front()};
  if ((*start - path.front()).norm() > 1e-9) local.push_back(*start);
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) local.push_back(grid.CenterOf(cells[i]));
  local.push_back(path[k]);
  Path2 refined = ShortcutPath(local, options_.local_horizon_m, [&](const Vec2& a, const Vec2& b, bool first) {
    return layer.SegmentPassable(a, b, first, /*avoid_caution=*/true);
  });
  refined.insert(refined.end(), path.begin() + static_cast<std::ptrdiff_t>(k) + 1, path.end());
  return refined;
}

std::optional<Path2> FarPlanner::SearchGraph(const Vec2& vehicle_m, bool attempt) {
  const ObstacleLayer& layer = Layer();
  std::optional<Path2> result;
  // Sources: the nodes the vehicle can drive straight to.
  std::vector<NodeCost> sources, targets;
  for (int n : graph_.NodesWithin(vehicle_m, options_.max_edge_m)) {
    if (!live_[static_cast<std::size_t>(n)]) continue;
    const Vec2 p = graph_.Node(n).head<2>();
    if (layer.SegmentPassable(vehicle_m, p, true)) sources.push_back({n, (p - vehicle_m).norm()});
  }
  for (int n = 0; n < static_cast<int>(graph_.NodeCount()); ++n) {
    if (!live_[static_cast<std::size_t>(n)]) continue;
    const double d = (graph_.Node(n).head<2>() - goal_m_).norm();
    if (goal_visible_[static_cast<std::size_t>(n)]) {
      targets.push_back({n, d});
    } else if (attempt &&
               (attempt_node_ < 0 ? attempted_.count(n) == 0 &&
                                        (graph_.Node(n).head<2>() - vehicle_m).norm() > options_.safe_horizon_m
                                  : n == attempt_node_)) {
      targets.push_back({n, options_.attempt_cost_factor * d});
    }
  }
  // Edges away from the vehicle are re-checked only when a path uses them: a blocked one is
  // removed and the search repeated; a path not drivable near the vehicle drops its source.
  for (int repair = 0; repair < 10 && !result && !sources.empty(); ++repair) {
    const std::optional<MultiPath> found = DijkstraPath(graph_, sources, targets);
    if (!found) break;
    bool blocked = false;
    for (std::size_t k = 1; k < found->nodes.size() && !blocked; ++k) {
      const int a = found->nodes[k - 1], b = found->nodes[k];
      if (!Visible(graph_.Node(a).head<2>(), graph_.Node(b).head<2>())) {
        graph_.RemoveEdge(a, b);
        blocked = true;
      }
    }
    if (blocked) continue;
    Path2 path{vehicle_m};
    for (int n : found->nodes) path.push_back(graph_.Node(n).head<2>());
    if (goal_visible_[static_cast<std::size_t>(found->nodes.back())]) {
      path.push_back(goal_m_);
    } else {
      attempt_node_ = found->nodes.back();
    }
    if (!PathSafe(path)) {
      const int first = found->nodes.front();
      sources.erase(std::remove_if(sources.begin(), sources.end(), [&](const NodeCost& c) { return c.node == first; }),
                    sources.end());
      continue;
    }
    result = std::move(path);
  }
  return result;
}

bool FarPlanner::Visible(const Vec2& a_m, const Vec2& b_m) const {
  const TraversabilityGrid& grid = map_.Grid();
  const auto clear = [&](const CellIndex& c) {
    const SolidCell* cell = solid_.Find(c);
    return grid.InRegion(c) && (cell == nullptr || cell->solid_near == 0);
  };
  return Layer().SegmentWalk(a_m, b_m, false, clear, clear);
}

bool FarPlanner::PathSafe(const Path2& path) const {
  double along_m = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool near = along_m < options_.safe_horizon_m;
    if (near ? !Layer().SegmentPassable(path[i - 1], path[i], i == 1) : !Visible(path[i - 1], path[i])) return false;
    along_m += (path[i] - path[i - 1]).norm();
  }
  return true;
}

void FarPlanner::UpdateSolid(const ContourExtraction& extraction) {
  const ObstacleLayer& layer = Layer();
  const std::vector<CellIndex>& disc = map_.Grid().InflationOffsets();
  changed_tiles_.clear();
  for (int r = 0; r < extraction.height; ++r) {
    for (int c = 0; c < extraction.width; ++c) {
      const CellIndex index{extraction.lo.x + c, extraction.lo.y + r};
      const bool solid = layer.IsConfirmedObstacle(index) &&
                         extraction.pillar[static_cast<std::size_t>(r) * extraction.width + c] == 0;
      const SolidCell* cell = solid_.Find(index);
      if ((cell != nullptr && cell->solid) == solid) continue;
      solid_.Mutable(index).solid = solid;
      const Vec2 c_m = map_.Grid().CenterOf(index);
      for (int dy = -1; dy <= 1; ++dy) {  // dilated by a tile (>= the inflation radius)
        for (int dx = -1; dx <= 1; ++dx) changed_tiles_.insert(ChangeTileKey(c_m + kChangeTileM * Vec2(dx, dy)));
      }
      for (const CellIndex& o : disc) {
        SolidCell& near = solid_.Mutable({index.x + o.x, index.y + o.y});
        near.solid_near = static_cast<std::uint16_t>(near.solid_near + (solid ? 1 : -1));
      }
    }
  }
}

void FarPlanner::FillGraphDiagnostics() {
  std::vector<int> index(graph_.NodeCount(), -1);
  diagnostics_.graph_nodes.clear();
  diagnostics_.graph_edges.clear();
  for (int n = 0; n < static_cast<int>(graph_.NodeCount()); ++n) {
    if (!live_[static_cast<std::size_t>(n)]) continue;
    index[static_cast<std::size_t>(n)] = static_cast<int>(diagnostics_.graph_nodes.size());
    diagnostics_.graph_nodes.push_back(graph_.Node(n));
  }
  for (const auto& [a, b] : graph_.EdgeList()) {
    diagnostics_.graph_edges.emplace_back(index[static_cast<std::size_t>(a)], index[static_cast<std::size_t>(b)]);
  }
  diagnostics_.graph_node_count = live_nodes_;
}

}  // namespace fpas::planner
