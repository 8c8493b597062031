#pragma once
// The run's result files (docs/metrics.md), written and read here only: metrics.json (per goal
// and per episode, as the paper's tables), graph.json (the final global graph) and
// planner_trace.csv (one row per planning cycle). Readers never throw on a bad file: they return
// nothing and say which field and why, so `fpas report` can name the file and report the rest.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fpas/app/harness/episode.h"

namespace fpas::app::records {

inline constexpr const char* kMetricsSchema = "fpas.metrics/1";

/// metrics.json of an episode (schema fpas.metrics/1).
std::string MetricsJson(const EpisodeResult& result);
/// graph.json: {"nodes": [[x, y, z], ...], "edges": [[i, j], ...]}.
std::string GraphJson(const EpisodeResult& result);
/// planner_trace.csv (columns: docs/metrics.md).
std::string PlanTraceCsv(const std::vector<PlanCycleRecord>& trace);

/// The per-goal fields of metrics.json that its readers use.
struct GoalRecord {
  int index = 0;
  Vec2 goal_m = Vec2::Zero();
  GoalStatus status = GoalStatus::kNotAttempted;
  bool reached = false;
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;
  double planner_time_ms_mean = 0.0;
  double map_update_ms_mean = 0.0;
  int planner_cycles = 0;
  double graph_nodes = 0.0;
  int collisions = 0;
  std::optional<double> contact_time_s;   ///< absent in files from before it was measured
  std::optional<double> min_clearance_m;  ///< absent likewise, or null for a leg never driven
  std::string unreachable_reason;         ///< unreachable legs only ("enclosed", "no frontier left", "no path")
};

/// The episode-level fields of metrics.json that its readers use.
struct MetricsRecord {
  std::string world;
  std::uint64_t world_seed = 0;
  std::string world_source;  ///< what --world named (a built-in or a file, as given)
  std::string planner;
  std::uint64_t seed = 0;
  bool success = false;
  std::string end_reason;
  int collisions = 0;
  std::optional<double> contact_time_s;   ///< absent in files from before it was measured
  std::optional<double> min_clearance_m;  ///< absent likewise
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::vector<GoalRecord> goals;
};

/// Reads a metrics.json of schema fpas.metrics/1. On any problem (unreadable, not JSON, wrong
/// schema, a field missing or of the wrong type) returns nullopt and sets *problem.
std::optional<MetricsRecord> ReadMetricsFile(const std::filesystem::path& file, std::string* problem);

}  // namespace fpas::app::records
