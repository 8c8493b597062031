#include "fpas/planner/fpas_planner.h"

#include "fpas/planner/grid_search.h"
#include "fpas/planner/path_tools.h"

#include <algorithm>
#include <cmath>

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::planner {

namespace {

Vec3 Lift(const Vec2& p, double z) { return {p.x(), p.y(), z}; }

// p itself when traversable, else the traversable cell centre nearest p within radius_m: a goal
// or frontier inside the inflation (next to a wall) is served from there.
std::optional<Vec2> NearestTraversableWithin(const TraversabilityGrid& grid, const Vec2& p, double radius_m) {
  return NearestAcceptedPoint(grid, p, radius_m, [&](const CellIndex& c) { return grid.IsTraversable(c); });
}

}  // namespace

FpasPlanner::FpasPlanner(const FpasOptions& options, std::string name)
    : CyclePlanner(options.shared, std::move(name),
                   /*free_space_view=*/options.goal_distance == FpasOptions::GoalDistanceRule::kMap,
                   options.cost_to_go_caution_radius_m),
      options_(options),
      frontiers_(options.frontiers),
      tree_(options.rrt),
      gain_(options.gain),
      dsvp_graph_(options.dsvp_graph),
      rng_(options.shared.seed) {
  if (options.delta_min_m <= 0.0 || options.delta_max_m <= options.delta_min_m) {
    throw InputError("FpasOptions: need 0 < delta_min_m < delta_max_m (got " + std::to_string(options.delta_min_m) +
                     ", " + std::to_string(options.delta_max_m) + ")");
  }
  if (options.k2_m <= 0.0) throw InputError("FpasOptions: k2_m must be > 0");
  if (options.goal_distance == FpasOptions::GoalDistanceRule::kMap) {
    cost_to_go_.emplace(options.cost_to_go_margin_m, options.cost_to_go_max_cells, options.cost_to_go_repair_budget,
                        options.cost_to_go_caution_cost_factor);
  }
}

double FpasPlanner::ToGoal(const Vec2& p_m) const {
  if (cost_to_go_) {
    if (const std::optional<double> cost = cost_to_go_->At(p_m)) return *cost;
  }
  return (p_m - goal_m_).norm();
}

std::optional<std::string> FpasPlanner::UnreachableReason() const {
  if (!cost_to_go_) return std::string("no path");  // the paper's reading: no path for long enough
  return unreachable_reason_;
}

void FpasPlanner::OnNewGoal() {
  previous_target_m_.reset();
  abandoned_targets_m_.clear();
  drive_exit_m_.reset();
  previous_subgoal_m_.reset();
  dwell_stage_ = Stage::kNone;
  path_stage_ = Stage::kNone;  // the cost-to-go field is brought up to date for the new goal
}

// Alg. 1-3, one cycle: frontiers, the tree and its gains, the global graph, then the stages.
std::optional<Path2> FpasPlanner::PlanPath(const Vec2& vehicle, const Vec2& goal_m, bool /*new_goal*/) {
  const TraversabilityGrid& grid = map_.Grid();
  Stopwatch watch;
  goal_m_ = goal_m;
  bool field_updated = false;
  if (cost_to_go_) {
    // The layer changes only within its trust range (plus the inflation) of the scans.
    const double reach_m = Layer().trust_range_m() + grid.options().inflation_radius_m + 2.0;
    // While the last cycle drove straight to the goal the field's repair waits (the stage rules
    // read it, but a stale field only delays a switch by a cycle).
    field_updated = !(path_stage_ == Stage::kDirectToGoal && cost_to_go_->valid());
    if (field_updated) {
      cost_to_go_->Update(Layer(), vehicle, goal_m, options_.shared.goal_tolerance_m, reach_m);
    } else {
      cost_to_go_->Defer(vehicle);
    }
  }
  const GoalDistance to_goal = [this](const Vec2& p) { return ToGoal(p); };
  if (cost_to_go_) diagnostics_.phase_ms.cost_to_go = watch.ElapsedMilliseconds();
  unreachable_reason_.reset();
  if (field_updated && cost_to_go_->Encloses(vehicle)) {
    // The known map walls the goal off (on a field brought up to date this cycle): no exploring
    // helps. The goal is declared unreachable once unreachable_after_cycles cycles have passed
    // without a path; the map may still open up until then, so the field is updated every cycle.
    unreachable_reason_ = "enclosed";
    path_stage_ = Stage::kNone;
    return std::nullopt;
  }
  watch.Restart();
  frontiers_.Update(grid, vehicle);
  diagnostics_.phase_ms.frontier = watch.ElapsedMilliseconds();
  const auto& local = frontiers_.Local();
  const double openness = Openness(local.size(), options_.n_max);
  diagnostics_.openness = openness;

  // Alg. 1 decides the stage; F_hat also steers the tree's sampling.
  StageDecision decision =
      SelectStage(vehicle, to_goal, local, frontiers_.Global(), options_.beta1_m, options_.beta2_m, options_.stage_margin);
  // Through the map, Alg. 1's question "is a global frontier a better bet than the local ones?"
  // has a direct answer: the optimistic drive to the goal leaves known space at one frontier; it
  // is a global one when that point lies beyond the local range. The answer changes only when the
  // map changes the drive, never as the vehicle rocks in place (the tunnel junction's flips).
  std::optional<Path2> drive = cost_to_go_ ? CostToGoPath(vehicle) : std::nullopt;
  // Beyond the local range as the frontier sets draw it (a straight-line radius): a bent drive to
  // a frontier 14 m away is still the reactive stage's, whose tree reaches it. No alternation:
  // once the replanning stage drives to an exit it keeps driving there until the exit itself
  // changes (reached, seen, or the map re-routes the drive); the distance alone crossing 16 m
  // back and forth as the car manoeuvres flipped the stage every few cycles (tunnel seed 5,
  // stalled 120 s at (24, 114)). While a repair is under way the drive descends a half-updated
  // field and may point anywhere: the committed exit is then reached over known cells instead.
  const double exit_match_m = options_.frontiers.cluster_size_m;
  if (drive && drive_exit_m_ && (drive->back() - *drive_exit_m_).norm() > exit_match_m && !cost_to_go_->settled()) {
    Frontier committed;
    committed.position_m = *drive_exit_m_;
    drive = KnownPathToSubgoal(vehicle, committed);
  }
  const bool same_exit = drive && drive_exit_m_ && (drive->back() - *drive_exit_m_).norm() <= exit_match_m;
  const bool drive_beyond_local =
      drive && (same_exit || (drive->back() - vehicle).norm() > options_.frontiers.local_radius_m);
  if (drive_beyond_local) {
    drive_exit_m_ = drive->back();
  } else {
    drive_exit_m_.reset();
  }
  if (drive && decision.best_local) decision.stage = drive_beyond_local ? Stage::kReplanning : Stage::kReactive;
  std::optional<Vec2> bias;
  if (decision.best_local) bias = local[*decision.best_local].position_m;
  const Stage wanted = StageAfterDwell(decision.stage, dwell_stage_, (vehicle - dwell_anchor_m_).norm(), dwell_cycles_,
                                       !local.empty(), options_.stage_dwell_m, options_.stage_dwell_max_cycles);

  // The dynamic RRT is maintained every cycle: both stages read its paths (Alg. 2 and 3).
  watch.Restart();
  tree_.Reroot(grid, vehicle);
  const std::size_t first_new = tree_.Nodes().size();
  tree_.Expand(grid, bias, rng_);
  diagnostics_.phase_ms.tree = watch.ElapsedMilliseconds();
  watch.Restart();
  auto& nodes = tree_.MutableNodes();
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    // Kept nodes that had no gain stay at 0 (explored space does not become unknown again).
    if (i >= first_new || nodes[i].gain > 0.0) nodes[i].gain = gain_.Gain(grid, nodes[i].position_m);
  }
  tree_.UpdatePathValues();
  diagnostics_.phase_ms.gain = watch.ElapsedMilliseconds();

  watch.Restart();
  UpdateGlobalGraph(vehicle, options_.adaptive_sampling ? openness : 0.0);

  std::optional<Path2> path = DirectPath(vehicle, goal_m);
  Stage stage = Stage::kDirectToGoal;
  if (!path && wanted == Stage::kReactive) {
    stage = Stage::kReactive;
    path = ReactiveStage(vehicle, goal_m);
    if (!path) {  // no informative path (Eq. 5 is empty): fall back to backtracking
      stage = Stage::kReplanning;
      path = ReplanningStage(vehicle);
    }
  } else if (!path) {
    stage = Stage::kReplanning;
    // Through the map the subgoal is where the optimistic drive leaves known space, and the way
    // there is the drive itself (the shortest over known cells). It need not be a frontier of the
    // global set: one seen beyond the local range never was local, so never became global.
    if (drive && (drive_beyond_local || local.empty())) {
      path = drive;
      diagnostics_.subgoal = Lift(drive->back(), grid.GroundZ(drive->back()));
    } else {
      path = ReplanningStage(vehicle);
    }
    if (!path && !local.empty()) {  // nothing to backtrack to: keep exploring locally
      stage = Stage::kReactive;
      path = ReactiveStage(vehicle, goal_m);
    }
  }
  if (!path && drive) {  // neither stage has a way: the known part of the optimistic drive
    stage = Stage::kReplanning;
    path = drive;
  }
  diagnostics_.phase_ms.graph = watch.ElapsedMilliseconds();
  // An honest unreachable: only when the known map walls the vehicle off from the goal, or no
  // frontier is left to explore (and so nothing this cycle found a way).
  if (!path && frontiers_.Local().empty() && frontiers_.Global().empty()) unreachable_reason_ = "no frontier left";
  if (path && stage != Stage::kDirectToGoal) {
    if (stage != dwell_stage_) {
      dwell_stage_ = stage;
      dwell_anchor_m_ = vehicle;
      dwell_cycles_ = 0;
    } else {
      ++dwell_cycles_;
    }
  }
  path_stage_ = stage;
  return path;
}

// After a failed search the previous path is driven on while it stays traversable.
bool FpasPlanner::PathStillUsable(const Path2& path) const {
  const TraversabilityGrid& grid = map_.Grid();
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!grid.SegmentTraversable(path[i - 1], path[i], i == 1)) return false;
  }
  return true;
}

// Once the goal is known free: straight there, or through the tree, or through the graph.
std::optional<Path2> FpasPlanner::DirectPath(const Vec2& vehicle_m, const Vec2& goal_requested_m) {
  const TraversabilityGrid& grid = map_.Grid();
  // A goal inside the inflation (next to a wall) is served by the nearest traversable cell within
  // the goal tolerance: arriving there counts as reaching it.
  const std::optional<Vec2> target = NearestTraversableWithin(grid, goal_requested_m, options_.shared.goal_tolerance_m);
  if (!target) return std::nullopt;
  const Vec2 goal_m = *target;
  if (grid.SegmentTraversable(vehicle_m, goal_m, true)) return Path2{vehicle_m, goal_m};
  const auto& nodes = tree_.Nodes();
  int best = -1;
  double best_cost = 0.0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const double d = (nodes[i].position_m - goal_m).norm();
    if (d > 1.5 * options_.rrt.extension_m) continue;
    const double cost = nodes[i].cost_m + d;
    if ((best < 0 || cost < best_cost) && grid.SegmentTraversable(nodes[i].position_m, goal_m)) {
      best = static_cast<int>(i);
      best_cost = cost;
    }
  }
  if (best >= 0) {
    Path2 path;
    for (int v : tree_.PathTo(best)) path.push_back(nodes[static_cast<std::size_t>(v)].position_m);
    path.front() = vehicle_m;
    path.push_back(goal_m);
    return path;
  }
  // Over known traversable cells: the goal's surroundings are mapped (docs/algorithm.md §6).
  // Through the map: the optimistic drive, when it reaches the goal over known cells (it keeps off
  // the walls where there is room, which the plain search below does not).
  if (cost_to_go_) {
    if (std::optional<Path2> drive = CostToGoPath(vehicle_m); drive && (drive->back() - goal_m).norm() <= grid.resolution_m()) {
      drive->push_back(goal_m);
      return drive;
    }
  }
  if (auto known = ShortestKnownPath(grid, vehicle_m, goal_m)) return known;
  // Through the global graph: only to a node with a traversable edge to the goal.
  for (int n : graph_.NodesWithin(goal_m, options_.delta_max_m * 2.0)) {
    if (!grid.SegmentTraversable(graph_.Node(n).head<2>(), goal_m)) continue;
    auto path = GraphPath(GraphStartNodes(vehicle_m), vehicle_m, graph_.Node(n).head<2>(), 0.0);
    if (path) {
      path->push_back(goal_m);
      return path;
    }
    break;  // the nearest connectable node is not reachable: the graph is split there
  }
  return std::nullopt;
}

// Alg. 2: the best tree path by Eq. 4 among those with I != 0 (Eq. 5).
std::optional<Path2> FpasPlanner::ReactiveStage(const Vec2& vehicle_m, const Vec2& goal_m) {
  const auto& nodes = tree_.Nodes();
  const double s = Sigmoid((vehicle_m - goal_m).norm(), options_.k1, options_.k2_m);
  // No alternation (issue "FPAS reaches every reachable goal"): a target this stage turned away
  // from is not taken back while anything else is on offer, until the vehicle reaches the one it
  // drives to. Targets at a corridor's ends traded the lead as the vehicle moved between them
  // (two, or three in turn); each trade turned the car round.
  const auto near = [](const std::optional<Vec2>& spot, const Vec2& p, double radius_m) {
    return spot && (p - *spot).norm() < radius_m;
  };
  const double choice_radius_m = options_.frontiers.cluster_size_m;
  if (near(previous_target_m_, vehicle_m, choice_radius_m)) abandoned_targets_m_.clear();  // arrived: progress
  const auto abandoned_near = [&](const Vec2& p) {
    for (const Vec2& a : abandoned_targets_m_) {
      if ((p - a).norm() < choice_radius_m) return true;
    }
    return false;
  };
  int best = -1;
  double best_obj = 0.0;
  double best_score = 0.0;
  bool best_abandoned = false;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (nodes[i].path_gain == 0.0) continue;
    // Eq. 2 with dist(n_end, g) read through the map (ToGoal): a branch toward a wall the goal
    // lies behind no longer looks closest.
    const double goal_dist_m = GoalDist(nodes[i].cost_m, ToGoal(nodes[i].position_m));
    if (!std::isfinite(goal_dist_m)) continue;  // the branch ends where the map walls off the goal
    const double obj = Objective(nodes[i].path_gain, s, goal_dist_m);
    // Commitment: the node the previous cycle chose keeps a bonus, so near-ties between random
    // tree paths do not flip the vehicle's heading every cycle (not in the paper; see docs).
    const bool previous = previous_target_m_ &&
                          (nodes[i].position_m - *previous_target_m_).norm() < 0.5 * options_.rrt.min_node_spacing_m;
    const double score = obj + (previous ? options_.shared.path_commitment_m : 0.0);
    const bool abandoned =
        cost_to_go_ && abandoned_near(nodes[i].position_m) && !near(previous_target_m_, nodes[i].position_m, choice_radius_m);
    // Any node beats an abandoned one; among equals, the score decides.
    if (best < 0 || (best_abandoned && !abandoned) || (abandoned == best_abandoned && score > best_score)) {
      best = static_cast<int>(i);
      best_obj = obj;
      best_score = score;
      best_abandoned = abandoned;
    }
  }
  if (best < 0) return std::nullopt;
  diagnostics_.best_objective = best_obj;
  const Vec2& chosen = nodes[static_cast<std::size_t>(best)].position_m;
  if (previous_target_m_ && !near(previous_target_m_, chosen, choice_radius_m)) {
    abandoned_targets_m_.push_back(*previous_target_m_);
    // A bounded memory (the oldest go first): the check is per tree node.
    if (abandoned_targets_m_.size() > kMaxAbandonedTargets) abandoned_targets_m_.erase(abandoned_targets_m_.begin());
  }
  previous_target_m_ = chosen;
  Path2 path;
  for (int v : tree_.PathTo(best)) path.push_back(nodes[static_cast<std::size_t>(v)].position_m);
  path.front() = vehicle_m;
  return path;
}

// Alg. 3 lines 11-12: the subgoal by Eq. 6, reached by Dijkstra on the global graph to the graph
// node nearest it, then over known traversable cells to the frontier itself. A frontier seen from
// afar (through a gap, down a corridor) may lie metres from any graph node: it is reachable when
// one of the graph nodes nearest it joins it through known free space. Frontiers no nearby graph
// node can join are dropped (they are "unreachable") and the next one is tried.
std::optional<Path2> FpasPlanner::ReplanningStage(const Vec2& vehicle_m) {
  // The graph nodes the vehicle can join, found once for every search below.
  const std::vector<int> starts = GraphStartNodes(vehicle_m);
  // A path that ends where the vehicle already is: the subgoal was reached and is still a
  // frontier, so it is one the vehicle cannot clear (docs/algorithm.md, "Visited frontiers").
  // Without this the vehicle parks there for good (a dead-end bay's inner corner).
  const auto arrived = [&](const std::optional<Path2>& path) {
    return path && (path->back() - vehicle_m).norm() <= options_.shared.goal_tolerance_m;
  };
  // The committed subgoal goes first; if it no longer leads anywhere it is forgotten.
  const GoalDistance to_goal = [this](const Vec2& p) { return ToGoal(p); };
  // A global frontier the known map walls off from the goal leads nowhere: dropped for good.
  for (std::size_t i = frontiers_.Global().size(); i-- > 0;) {
    if (!std::isfinite(to_goal(frontiers_.Global()[i].position_m))) frontiers_.DropGlobal(i);
  }
  if (const std::optional<Frontier> committed =
          CommittedSubgoal(previous_subgoal_m_, frontiers_.Global(), frontiers_.Local(), to_goal,
                           options_.subgoal_match_radius_m, options_.subgoal_switch_margin_m)) {
    std::optional<Path2> path = PathToSubgoal(starts, vehicle_m, *committed);
    if (path && !arrived(path)) return path;
    if (path) frontiers_.MarkVisited(committed->position_m);
  }
  previous_subgoal_m_.reset();
  // Frontiers are judged unreachable only from a vehicle that is on the graph: off it (halfway up
  // a garage ramp, where the map is in flux) every search fails, and dropping frontiers for that
  // wiped out the garage's whole frontier set and declared the goal upstairs unreachable.
  if (starts.empty()) return std::nullopt;
  std::vector<bool> tried(frontiers_.Global().size(), false);
  std::vector<std::size_t> unreachable;
  std::vector<Vec2> visited;
  std::optional<Path2> path;
  for (int attempt = 0; attempt < options_.max_subgoal_attempts && !path; ++attempt) {
    const auto index = options_.stage_margin == StageMargin::kCostToGo
                           ? LeastCostToGo(frontiers_.Global(), vehicle_m, to_goal, tried)
                           : ClosestToGoal(frontiers_.Global(), to_goal, tried);
    if (!index) break;
    tried[*index] = true;
    const Frontier candidate = frontiers_.Global()[*index];
    path = PathToSubgoal(starts, vehicle_m, candidate);
    // The graph may not serve a frontier the vehicle can reach (a corridor the sparse graph has
    // no node in yet): through the map, a frontier is dropped only when no known path joins it.
    if (!path && cost_to_go_) path = KnownPathToSubgoal(vehicle_m, candidate);
    // Unreachable: no nearby graph node joins it, or Dijkstra cannot reach those that do.
    if (!path) unreachable.push_back(*index);
    if (arrived(path)) {
      path.reset();
      visited.push_back(candidate.position_m);
    }
  }
  std::sort(unreachable.rbegin(), unreachable.rend());
  for (std::size_t i : unreachable) frontiers_.DropGlobal(i);
  // After the drops by index: marking re-orders nothing but removes entries.
  for (const Vec2& spot : visited) frontiers_.MarkVisited(spot);
  if (!path) previous_subgoal_m_.reset();
  return path;
}

// The optimistic drive's cells from the vehicle while they are known traversable; it ends where
// the drive enters unknown space (a frontier), and is no path when it runs into a known obstacle
// first (the free-space view has not confirmed it yet) or is shorter than a cell.
std::optional<Path2> FpasPlanner::CostToGoPath(const Vec2& vehicle_m) const {
  const TraversabilityGrid& grid = map_.Grid();
  // The vehicle may stand in an inflation: the first cells need not be traversable, until the
  // first one that is (standing on one, there is nothing to leave). The descent is cut where the
  // walk below stops (it may run hundreds of metres on to the goal), and after a bounded number
  // of cells: on a half-repaired field a greedy descent can run in circles.
  const bool starts_traversable = grid.IsTraversable(grid.IndexOf(vehicle_m));
  bool still_leaving = !starts_traversable;
  std::size_t descended = 0;
  const std::vector<CellIndex> cells = cost_to_go_->PathFrom(vehicle_m, [&](const CellIndex& c) {
    if (++descended > kMaxDriveCells) return false;
    if (grid.IsTraversable(c)) {
      still_leaving = false;
      return true;
    }
    return still_leaving && grid.State(c) != CellState::kObstacle;
  });
  Path2 path{vehicle_m};
  bool leaving = !starts_traversable;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (grid.IsTraversable(cells[i])) {
      leaving = false;
      path.push_back(grid.CenterOf(cells[i]));
      continue;
    }
    if (leaving && grid.State(cells[i]) != CellState::kObstacle) continue;
    if (grid.State(cells[i]) != CellState::kUnknown) return std::nullopt;
    break;
  }
  if (path.size() < 2 || (path.back() - vehicle_m).norm() < grid.resolution_m()) return std::nullopt;
  return path;
}

// Over known traversable cells from the vehicle to the subgoal, in a window around both.
std::optional<Path2> FpasPlanner::KnownPathToSubgoal(const Vec2& vehicle_m, const Frontier& subgoal) {
  const TraversabilityGrid& grid = map_.Grid();
  const std::optional<Vec2> target = NearestTraversableWithin(grid, subgoal.position_m, options_.shared.goal_tolerance_m);
  if (!target) return std::nullopt;
  std::optional<Path2> path = ShortestKnownPath(grid, vehicle_m, *target);
  if (!path) return std::nullopt;
  diagnostics_.subgoal = Lift(subgoal.position_m, subgoal.ground_z_m);
  previous_subgoal_m_ = subgoal.position_m;
  return path;
}

// Graph from the vehicle to a node near the subgoal, then known space from that node to it.
std::optional<Path2> FpasPlanner::PathToSubgoal(const std::vector<int>& starts, const Vec2& vehicle_m,
                                               const Frontier& subgoal) {
  const TraversabilityGrid& grid = map_.Grid();
  const std::optional<Vec2> target = NearestTraversableWithin(grid, subgoal.position_m, options_.shared.goal_tolerance_m);
  if (!target) return std::nullopt;
  std::vector<int> candidates = graph_.NodesWithin(subgoal.position_m, options_.subgoal_connect_radius_m);
  if (candidates.empty() && graph_.NodeCount() > 0) candidates.push_back(graph_.NearestNode(subgoal.position_m));
  if (candidates.size() > 3) candidates.resize(3);  // nearest first
  for (int node : candidates) {
    const Vec2 node_m = graph_.Node(node).head<2>();
    std::optional<Path2> tail;
    if (grid.SegmentTraversable(node_m, *target)) {
      tail = Path2{node_m, *target};
    } else {
      GridSearchOptions window;
      window.window_margin_m = 4.0;  // a detour around the corner the frontier was seen past
      tail = ShortestKnownPath(grid, node_m, *target, window);
    }
    if (!tail) continue;
    std::optional<Path2> path = GraphPath(starts, vehicle_m, node_m, 0.0);
    if (!path) continue;
    path->insert(path->end(), tail->begin() + 1, tail->end());
    diagnostics_.subgoal = Lift(subgoal.position_m, subgoal.ground_z_m);
    previous_subgoal_m_ = subgoal.position_m;
    return path;
  }
  return std::nullopt;
}

// Up to 4 nodes near `from` with a traversable way onto them, nearest first: the nearest one may
// sit in a fragment the blocked-edge repairs cut off from the rest of the graph (seen in the
// garage: the vehicle's nearest node reached nothing, and every frontier was dropped).
std::vector<int> FpasPlanner::GraphStartNodes(const Vec2& from_m) const {
  std::vector<int> starts;
  for (int n : graph_.NodesWithin(from_m, options_.delta_max_m * 2.0)) {
    if (map_.Grid().SegmentTraversable(from_m, graph_.Node(n).head<2>(), true)) starts.push_back(n);
    if (starts.size() == 4) break;
  }
  return starts;
}

// Dijkstra between the graph node nearest the vehicle (with a traversable way onto it) and the
// node nearest `to` (within to_radius_m; 0 = exactly the node at `to`). Edges found blocked on
// the current map are removed and the search repeated ("replan when the path ahead is blocked").
std::optional<Path2> FpasPlanner::GraphPath(const std::vector<int>& starts, const Vec2& from_m, const Vec2& to_m,
                                           double to_radius_m) {
  const TraversabilityGrid& grid = map_.Grid();
  const auto goals = graph_.NodesWithin(to_m, std::max(to_radius_m, 1e-6));
  if (starts.empty() || goals.empty()) return std::nullopt;
  // The node nearest `to`, or the next ones when removed (blocked) edges have cut it off.
  for (std::size_t goal_rank = 0; goal_rank < std::min<std::size_t>(goals.size(), 3); ++goal_rank) {
    for (int start : starts) {
      for (int repair = 0; repair < 8; ++repair) {
        auto nodes = DijkstraPath(graph_, start, goals[goal_rank]);
        if (!nodes) break;
        bool blocked = false;
        for (std::size_t i = 1; i < nodes->size() && !blocked; ++i) {
          const int a = (*nodes)[i - 1];
          const int b = (*nodes)[i];
          if (!grid.SegmentTraversable(graph_.Node(a).head<2>(), graph_.Node(b).head<2>())) {
            graph_.RemoveEdge(a, b);
            blocked = true;
          }
        }
        if (blocked) continue;
        Path2 path{from_m};
        for (int n : *nodes) path.push_back(graph_.Node(n).head<2>());
        return path;
      }
    }
  }
  return std::nullopt;
}

// Alg. 3 lines 4-10, run every cycle: nodes of tree paths with I > 0 (and the vehicle's own
// position, so the driven route stays connected) join the graph when Eq. 8 accepts their spacing.
void FpasPlanner::UpdateGlobalGraph(const Vec2& vehicle_m, double openness) {
  const bool dsvp = options_.graph_rule == FpasOptions::GraphRule::kDsvp;  // dsvp-rrt: DSVP's rules
  const Vec3 keypose = Lift(vehicle_m, map_.Grid().GroundZ(vehicle_m));
  if (dsvp) {
    dsvp_graph_.AddKeypose(graph_, map_.Grid(), keypose);
  } else {
    TryAddGraphNode(keypose, openness);
  }
  // The tree feeds the graph only while the vehicle explores (the paper's two stages): while it
  // drives straight to a goal it already sees (the direct stage, not in the paper), the tree's
  // branches still reach the permanent fringe of the known map (unknown beyond the free range, in
  // trunks' shadows), which makes them "informative", and each cycle's fresh random samples there
  // would pack the whole band at delta_min spacing: the graph grew with the time spent driving
  // known ground (the soak, docs/performance.md: +11 % nodes in one lap of a known circuit).
  if (path_stage_ == Stage::kDirectToGoal) return;
  const auto& nodes = tree_.Nodes();
  std::vector<bool> on_informative_path(nodes.size(), false);
  for (std::size_t i = nodes.size(); i-- > 1;) {
    if (nodes[i].path_gain > 0.0) on_informative_path[i] = true;
    if (on_informative_path[i] && nodes[i].parent > 0) on_informative_path[static_cast<std::size_t>(nodes[i].parent)] = true;
  }
  for (std::size_t i = 1; i < nodes.size(); ++i) {  // parents first: the graph grows outward
    if (!on_informative_path[i]) continue;
    const Vec3 p = Lift(nodes[i].position_m, nodes[i].ground_z_m);
    if (dsvp) {
      dsvp_graph_.AddPathVertex(graph_, map_.Grid(), p);
    } else {
      TryAddGraphNode(p, openness);
    }
  }
}

void FpasPlanner::TryAddGraphNode(const Vec3& p, double openness) {
  const Vec2 xy = p.head<2>();
  const int nearest = graph_.NearestNode(xy);
  if (nearest < 0) {
    graph_.AddNode(p);
    return;
  }
  const double d = (graph_.Node(nearest).head<2>() - xy).norm();
  if (!AdaptiveSpacingAccepts(d, options_.delta_min_m, options_.delta_max_m, openness)) return;
  const TraversabilityGrid& grid = map_.Grid();
  std::vector<int> neighbours;
  for (int n : graph_.NodesWithin(xy, options_.delta_max_m * (1.0 + openness))) {
    if (grid.SegmentTraversable(graph_.Node(n).head<2>(), xy, true)) neighbours.push_back(n);
  }
  if (neighbours.empty()) return;  // an isolated node would only mislead Dijkstra
  const int id = graph_.AddNode(p);
  for (int n : neighbours) graph_.AddEdge(id, n, (graph_.Node(n).head<2>() - xy).norm());
}

// Greedy traversable shortcuts (look-ahead <= 10 m), then waypoints every path_spacing_m.
Path2 FpasPlanner::FinishPath(const Path2& path) const {
  const TraversabilityGrid& grid = map_.Grid();
  // Through the map, shortcuts of the field's drives (replanning, direct) also stay out of the
  // caution zone past the first segment, as `grid`'s do: they must not bring a path back against
  // the walls the field kept it away from. The reactive stage's tree paths are shortcut as the
  // paper's (in a 3 m corridor the caution zone leaves a 1 m band, and tree paths forced to their
  // raw edges there made the stage's choice flip between the corridor's ends).
  const bool avoid_caution = cost_to_go_ && options_.cost_to_go_caution_radius_m > 0.0 && path_stage_ != Stage::kReactive;
  const Path2 shortcut = ShortcutPath(path, 10.0, [&](const Vec2& a, const Vec2& b, bool first) {
    if (!grid.SegmentTraversable(a, b, first)) return false;
    return !avoid_caution || Layer().SegmentPassable(a, b, first, /*avoid_caution=*/true);
  });
  return ResamplePath(shortcut, options_.shared.path_spacing_m);
}

void FpasPlanner::FillDiagnostics() {
  auto lift_all = [](const std::vector<Frontier>& fs) {
    std::vector<Vec3> out;
    out.reserve(fs.size());
    for (const Frontier& f : fs) out.push_back(Lift(f.position_m, f.ground_z_m));
    return out;
  };
  diagnostics_.local_frontiers = lift_all(frontiers_.Local());
  diagnostics_.global_frontiers = lift_all(frontiers_.Global());
  diagnostics_.tree_nodes.clear();
  diagnostics_.tree_parents.clear();
  for (const RrtNode& n : tree_.Nodes()) {
    diagnostics_.tree_nodes.push_back(Lift(n.position_m, n.ground_z_m));
    diagnostics_.tree_parents.push_back(n.parent);
  }
  // The graph changes on few cycles; copying it on every one was 7 % of a tunnel cycle (perf).
  if (!diagnostics_graph_revision_ || *diagnostics_graph_revision_ != graph_.revision()) {
    diagnostics_.graph_nodes = graph_.Nodes();
    diagnostics_.graph_edges = graph_.EdgeList();
    diagnostics_graph_revision_ = graph_.revision();
  }
  diagnostics_.graph_node_count = graph_.NodeCount();
  diagnostics_.tree_node_count = tree_.Nodes().size();
}

}  // namespace fpas::planner
