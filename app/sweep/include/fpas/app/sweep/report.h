#pragma once
// `fpas report`: a sweep folder (DIR/<world>/<planner>/seed-<S>/metrics.json, status.json)
// merged into the paper's tables, with the columns the paper lacks and the ablation.
//
// What counts where (docs/benchmark.md):
// - Planner time and travel per goal: episodes that reached that goal. The "all" row: episodes
//   that reached every goal; time = mean over the goals of the per-goal means (the paper's
//   "Average"), travel = the episode's total (the paper's "Total").
// - Success rate: over every episode found, a failed process (status.json, no metrics) included.
// - Collisions, episodes with no contact, map update time, wall time: episodes with metrics;
//   the median min clearance: episodes whose metrics.json has min_clearance_m. Suboptimality and graph nodes:
//   successful episodes (a leg cut short says nothing about path quality).
// - Spread: the sample standard deviation over seeds; n says how many episodes count.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fpas/app/sweep/episode_status.h"

namespace fpas::app::sweep {

/// One episode folder as found.
struct EpisodeEntry {
  std::string world;
  std::string planner;
  std::uint64_t seed = 0;
  std::optional<MetricsRecord> metrics;       ///< a complete metrics.json
  std::optional<EpisodeStatusRecord> status;  ///< set for a failed episode (no metrics)
};

/// A file the report could not use: a path relative to the sweep folder and why.
struct FolderProblem {
  std::string path;
  std::string why;
};

/// One bench.json (or a shard's bench.shard-<i>-of-<N>.json), for the report's header.
struct SweepRecord {
  std::string file;
  std::string command;
  std::string date_utc;
  std::string machine;  ///< "CPU model, N cores"
  std::string fpas_version;
};

struct BenchFolder {
  std::vector<EpisodeEntry> episodes;   ///< usable ones: with metrics, or failed with a status
  std::vector<FolderProblem> problems;  ///< missing or corrupt files; those folders are left out
  std::vector<SweepRecord> sweeps;
};

/// Reads every DIR/<world>/<planner>/seed-<S>. Throws InputError when DIR is not a folder or holds
/// no episode folder at all; any other bad file becomes a FolderProblem and the rest is read.
BenchFolder LoadBenchFolder(const std::filesystem::path& dir);

/// Mean and spread of one quantity over seeds.
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation; 0 for n < 2
  double min = 0.0;
  double max = 0.0;
};
Summary Summarize(const std::vector<double>& values);

/// A row of the paper's tables: one planner at one goal (0: the whole episode) of one world.
struct PaperTableRow {
  std::string world;
  int goal = 0;
  std::string planner;
  Summary planner_time_ms;
  Summary travel_distance_m;
  std::optional<double> paper_planner_time_ms;
  std::optional<double> paper_travel_distance_m;
};

/// The columns the paper lacks, per world and planner.
struct OutcomeRow {
  std::string world;
  std::string planner;
  std::size_t episodes = 0;     ///< with metrics + failed processes
  std::size_t successes = 0;    ///< every goal reached
  std::size_t failed_runs = 0;  ///< crashed / timed out / no metrics
  Summary collisions;
  std::size_t with_metrics = 0;  ///< episodes with metrics (failed processes excluded)
  std::size_t no_contact = 0;    ///< of those, episodes with no collision (no chassis contact at all)
  /// Median over episodes of the episode's min_clearance_m; n: the episodes that recorded it
  /// (files from before it was measured lack it).
  std::optional<double> min_clearance_median_m;
  std::size_t min_clearance_n = 0;
  Summary suboptimality;  ///< travel / omniscient optimum
  Summary map_update_ms;  ///< per scan, over the episode
  Summary wall_time_s;
};

/// The ablation: fpas-fixed (openness ignored) against fpas, per world that has both.
struct AblationRow {
  std::string world;
  std::string metric;  ///< graph_nodes | planner_time_ms | travel_distance_m
  Summary fixed;
  Summary adaptive;
  std::optional<double> paper_fixed;
  std::optional<double> paper_adaptive;
};

/// An episode that did not reach every goal, and why.
struct UnsuccessfulEpisode {
  std::string world;
  std::string planner;
  std::uint64_t seed = 0;
  std::string result;
};

struct Report {
  std::vector<SweepRecord> sweeps;
  std::size_t episodes_with_metrics = 0;
  std::size_t failed_runs = 0;
  std::vector<FolderProblem> problems;
  std::vector<PaperTableRow> paper_rows;  ///< world, then goal (0 last), then planner
  std::vector<OutcomeRow> outcome_rows;
  std::vector<AblationRow> ablation_rows;
  std::vector<UnsuccessfulEpisode> unsuccessful;
};

Report BuildReport(const BenchFolder& folder);

/// Markdown: a header, then the tables (docs/benchmark.md shows one).
std::string FormatMarkdown(const Report& report);
/// CSV, one row per number: table,world,goal,planner,metric,n,mean,sd,min,max,paper.
std::string FormatCsv(const Report& report);

}  // namespace fpas::app::sweep
