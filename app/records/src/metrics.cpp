#include "fpas/app/records/metrics.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "fpas/app/records/json_file.h"
#include "fpas/app/records/version.h"

namespace fpas::app::records {

using nlohmann::json;

std::string PlanTraceCsv(const std::vector<PlanCycleRecord>& trace) {
  std::ostringstream out;
  out.precision(7);
  out << "t,goal,x,y,yaw,status,stage,reused_previous_path,local_frontiers,global_frontiers,subgoal_x,subgoal_y,"
         "path_length_m,path_end_x,path_end_y,openness,plan_ms,map_update_ms,graph_nodes,tree_nodes,recoveries,"
         "layer_ms,cost_to_go_ms,frontier_ms,tree_ms,gain_ms,graph_ms\n";
  for (const PlanCycleRecord& r : trace) {
    out << r.time_s << ',' << r.goal_index << ',' << r.pose_estimate.position_m.x() << ',' << r.pose_estimate.position_m.y() << ','
        << r.pose_estimate.yaw_rad << ',' << planner::ToString(r.status) << ',' << planner::ToString(r.stage) << ','
        << (r.reused_previous_path ? 1 : 0) << ',' << r.local_frontiers << ',' << r.global_frontiers << ',';
    if (r.subgoal_m) out << r.subgoal_m->x() << ',' << r.subgoal_m->y();  // empty cells: no subgoal this cycle
    else out << ',';
    out << ',' << r.path_length_m << ',';
    if (r.path_end_m) out << r.path_end_m->x() << ',' << r.path_end_m->y();
    else out << ',';
    out << ',' << r.openness << ',' << r.plan_ms << ',' << r.map_update_ms << ',' << r.graph_nodes << ',' << r.tree_nodes << ','
        << r.recoveries << ',' << r.phase_ms.layer << ',' << r.phase_ms.cost_to_go << ',' << r.phase_ms.frontier << ',' << r.phase_ms.tree << ','
        << r.phase_ms.gain << ',' << r.phase_ms.graph << '\n';
  }
  return out.str();
}

namespace {

/// A leg never driven measured nothing: null rather than a clearance.
nlohmann::ordered_json MeasuredClearance(const GoalMetrics& g) {
  if (g.status == GoalStatus::kNotAttempted) return nullptr;
  return g.min_clearance_m;
}

/// A field that older files lack (or hold null, for a leg never driven): nullopt.
std::optional<double> OptionalNumber(const JsonFields& f, const std::string& name) {
  if (!f.Has(name) || f.Get(name).is_null()) return std::nullopt;
  return f.Number(name);
}

/// A leg never driven measured nothing: null. The RSS figures are the process's (docs/metrics.md).
nlohmann::ordered_json Resources(const GoalMetrics& g) {
  if (g.status == GoalStatus::kNotAttempted) return nullptr;
  const LegResources& r = g.resources;
  return {{"peak_rss_mib", r.peak_rss_mib},
          {"rss_mib", r.rss_mib},
          {"graph_nodes", r.graph_nodes},
          {"graph_edges", r.graph_edges},
          {"octree_mib", r.octree_mib},
          {"octree_leaves", r.octree_leaves},
          {"grid_tiles", r.grid_tiles},
          {"known_area_m2", r.known_area_m2},
          {"trajectory_samples", r.trajectory_samples},
          {"plan_trace_rows", r.plan_trace_rows}};
}

}  // namespace

std::string MetricsJson(const EpisodeResult& r) {
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const GoalMetrics& g : r.goals) {
    goals.push_back({{"index", g.index},
                     {"goal", {g.goal_m.x(), g.goal_m.y()}},
                     {"reached", g.reached},
                     {"status", ToString(g.status)},
                     {"travel_distance_m", g.travel_distance_m},
                     {"optimal_distance_m", g.optimal_distance_m},
                     {"suboptimality", g.optimal_distance_m > 0.0 && g.reached ? g.travel_distance_m / g.optimal_distance_m : 0.0},
                     {"planner_time_ms_mean", g.planner_time_ms_mean},
                     {"planner_time_ms_median", g.planner_time_ms_median},
                     {"map_update_ms_mean", g.map_update_ms_mean},
                     {"map_update_ms_median", g.map_update_ms_median},
                     {"planner_cycles", g.planner_cycles},
                     {"replanning_cycles", g.replanning_cycles},
                     {"graph_nodes", g.graph_nodes},
                     {"collisions", g.collisions},
                     {"contact_time_s", g.contact_time_s},
                     {"min_clearance_m", MeasuredClearance(g)},
                     {"recoveries", g.recoveries},
                     {"sim_time_s", g.sim_time_s},
                     {"final_distance_to_goal_m", g.final_distance_to_goal_m},
                     {"resources", Resources(g)}});
    // Only where there is one: the key's absence keeps every other leg's record as it was.
    if (g.status == GoalStatus::kUnreachable) goals.back()["unreachable_reason"] = g.unreachable_reason;
  }
  nlohmann::ordered_json collisions = nlohmann::ordered_json::array();
  for (const sim::ContactEvent& c : r.collision_events) {
    collisions.push_back({{"time_s", c.start_time_s}, {"obstacle", c.obstacle_name}, {"position", {c.position_world.x(), c.position_world.y(), c.position_world.z()}}});
  }
  const nlohmann::ordered_json metrics = {{"schema", kMetricsSchema},
                                       {"fpas_version", FpasVersion()},
                                       {"world", r.world},
                                       {"world_seed", r.world_seed},
                                       {"world_source", r.world_source},
                                       {"planner", r.planner},
                                       {"seed", r.seed},
                                       {"success", r.success},
                                       {"end_reason", r.end_reason},
                                       {"collisions", r.collisions},
                                       {"contact_time_s", r.contact_time_s},
                                       {"min_clearance_m", r.min_clearance_m},
                                       {"recoveries", r.recoveries},
                                       {"travel_distance_m", r.travel_distance_m},
                                       {"optimal_distance_m", r.optimal_distance_m},
                                       {"sim_time_s", r.sim_time_s},
                                       {"wall_time_s", r.wall_time_s},
                                       {"real_time_factor", r.real_time_factor},
                                       {"lidar_scan_ms_median", r.lidar_ms_median},
                                       {"goals", goals},
                                       {"collision_events", collisions}};
  return metrics.dump(2) + "\n";
}

std::string GraphJson(const EpisodeResult& r) {
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const Vec3& n : r.final_graph_nodes) nodes.push_back({n.x(), n.y(), n.z()});
  for (const auto& [a, b] : r.final_graph_edges) edges.push_back({a, b});
  return nlohmann::json{{"nodes", nodes}, {"edges", edges}}.dump() + "\n";
}


namespace {

GoalRecord ReadGoal(const json& object, std::size_t position) {
  const JsonFields f(object, "goals[" + std::to_string(position) + "]");
  GoalRecord g;
  g.index = f.Int("index");
  const json& goal = f.Get("goal");
  if (!goal.is_array() || goal.size() != 2 || !goal[0].is_number() || !goal[1].is_number()) {
    throw FieldError("field '" + f.Name("goal") + "' is not [x, y]");
  }
  g.goal_m = Vec2(goal[0].get<double>(), goal[1].get<double>());
  const std::string status = f.String("status");
  const std::optional<GoalStatus> parsed = ParseGoalStatus(status);
  if (!parsed) throw FieldError("field '" + f.Name("status") + "' is '" + status + "', not a goal status");
  g.status = *parsed;
  g.reached = f.Bool("reached");
  g.travel_distance_m = f.Number("travel_distance_m");
  g.optimal_distance_m = f.Number("optimal_distance_m");
  g.planner_time_ms_mean = f.Number("planner_time_ms_mean");
  g.map_update_ms_mean = f.Number("map_update_ms_mean");
  g.planner_cycles = f.Int("planner_cycles");
  g.graph_nodes = f.Number("graph_nodes");
  g.collisions = f.Int("collisions");
  g.contact_time_s = OptionalNumber(f, "contact_time_s");
  g.min_clearance_m = OptionalNumber(f, "min_clearance_m");
  if (f.Has("unreachable_reason")) g.unreachable_reason = f.String("unreachable_reason");
  return g;
}

}  // namespace

std::optional<MetricsRecord> ReadMetricsFile(const std::filesystem::path& file, std::string* problem) {
  const std::optional<json> parsed = ParseJsonFile(file, problem);
  if (!parsed) return std::nullopt;
  try {
    const JsonFields top(*parsed, "");
    top.CheckSchema(kMetricsSchema);
    MetricsRecord m;
    m.world = top.String("world");
    m.world_seed = top.Unsigned("world_seed");
    m.world_source = top.Has("world_source") ? top.String("world_source") : m.world;
    m.planner = top.String("planner");
    m.seed = top.Unsigned("seed");
    m.success = top.Bool("success");
    m.end_reason = top.String("end_reason");
    m.collisions = top.Int("collisions");
    m.contact_time_s = OptionalNumber(top, "contact_time_s");
    m.min_clearance_m = OptionalNumber(top, "min_clearance_m");
    m.travel_distance_m = top.Number("travel_distance_m");
    m.optimal_distance_m = top.Number("optimal_distance_m");
    m.sim_time_s = top.Number("sim_time_s");
    m.wall_time_s = top.Number("wall_time_s");
    const json& goals = top.Get("goals");
    if (!goals.is_array()) throw FieldError("field 'goals' is not an array");
    for (std::size_t k = 0; k < goals.size(); ++k) m.goals.push_back(ReadGoal(goals[k], k));
    if (m.goals.empty()) throw FieldError("field 'goals' is empty");
    return m;
  } catch (const FieldError& e) {
    *problem = e.what();
    return std::nullopt;
  }
}

}  // namespace fpas::app::records
