#pragma once
// What a sweep adds to an episode folder: status.json (how the episode's process ended, written by
// `fpas bench`). The run's own files (metrics.json, ...) are records/'s. The reader never throws
// on a bad file: it returns nothing and says which field and why.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fpas/app/records/metrics.h"

namespace fpas::app::sweep {

/// The files a sweep adds to an episode folder.
inline constexpr const char* kStatusFile = "status.json";
inline constexpr const char* kRunLogFile = "run.log";

using records::GoalRecord;
using records::MetricsRecord;
using records::ReadMetricsFile;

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
