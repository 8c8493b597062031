#pragma once
// What a sweep leaves in an episode folder and how it is read back: metrics.json (written by
// `fpas run`, docs/metrics.md) and status.json (written by `fpas bench`: how the episode's process
// ended). Readers never throw on a bad file: they return nothing and say which field and why,
// so `fpas report` can name the file and report the rest.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fpas::app::sweep {

/// The per-goal fields of metrics.json the benchmark tables use.
struct GoalRecord {
  int index = 0;
  std::string status;  ///< reached | unreachable | timeout | left the world | not attempted
  bool reached = false;
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;
  double planner_time_ms_mean = 0.0;
  double map_update_ms_mean = 0.0;
  int planner_cycles = 0;
  double graph_nodes = 0.0;
  int collisions = 0;
};

/// The episode-level fields of metrics.json the benchmark tables use.
struct MetricsRecord {
  std::string world;
  std::uint64_t world_seed = 0;
  std::string planner;
  std::uint64_t seed = 0;
  bool success = false;
  std::string end_reason;
  int collisions = 0;
  double travel_distance_m = 0.0;
  double optimal_distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::vector<GoalRecord> goals;
};

/// Reads a metrics.json of schema fpas.metrics/1. On any problem (unreadable, not JSON, wrong
/// schema, a field missing or of the wrong type) returns nullopt and sets *problem.
std::optional<MetricsRecord> ReadMetricsFile(const std::filesystem::path& file, std::string* problem);

/// How an episode's process ended, as the sweep saw it.
enum class EpisodeOutcome {
  kCompleted,    ///< the run wrote metrics.json (exit 0: every goal reached; exit 1: not every goal)
  kFailed,       ///< crashed, timed out, or exited without metrics.json
  kInterrupted,  ///< the sweep was stopped (Ctrl-C, SIGTERM) while it ran
};
const char* ToString(EpisodeOutcome outcome);

struct EpisodeStatusRecord {
  std::string world;
  std::uint64_t world_seed = 0;
  std::string planner;
  std::uint64_t seed = 0;
  EpisodeOutcome outcome = EpisodeOutcome::kFailed;
  std::string reason;              ///< e.g. "timed out after 600 s (process group killed)"
  std::optional<int> exit_code;    ///< when the process exited
  std::optional<int> term_signal;  ///< when a signal ended it
  bool timed_out = false;
  double wall_time_s = 0.0;
  std::string started_utc;           ///< ISO 8601
  std::vector<std::string> command;  ///< argv of the episode's process
};

/// status.json (schema fpas.episode-status/1).
std::string StatusJson(const EpisodeStatusRecord& status);
/// Reads a status.json back; nullopt and *problem on any problem.
std::optional<EpisodeStatusRecord> ReadStatusFile(const std::filesystem::path& file, std::string* problem);

}  // namespace fpas::app::sweep
