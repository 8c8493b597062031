#pragma once
// The run folder (`fpas run --out DIR`, docs/cli.md): the one owner of its file names, of what is
// written into it and of how it is read back. `fpas plot` and `fpas render` find everything from
// run.json, so they work from any directory on a folder made anywhere.
//
//   run.json            what ran: version, world source (absolute paths), seeds, goals, options
//   metrics.json        the result per goal and per episode (records/metrics.h)
//   trajectory.csv      the chassis at the control rate
//   graph.json          the planner's final global graph
//   planner_trace.csv   one row per planning cycle
//   episode.fpaslog     every video frame, for fpas render (film/)

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fpas/app/harness/episode.h"
#include "fpas/app/records/metrics.h"
#include "fpas/worlds/world_source.h"

namespace fpas::app::records {

/// The file names of a run folder, named here only.
struct RunFiles {
  static constexpr const char* kRun = "run.json";
  static constexpr const char* kMetrics = "metrics.json";
  static constexpr const char* kTrajectory = "trajectory.csv";
  static constexpr const char* kGraph = "graph.json";
  static constexpr const char* kPlanTrace = "planner_trace.csv";
  static constexpr const char* kEpisodeLog = "episode.fpaslog";
};

inline constexpr const char* kRunSchema = "fpas.run/1";

/// run.json: enough to tell any two runs apart and to run, plot or film one again.
struct RunDescription {
  std::string fpas_version;
  worlds::WorldSource world;  ///< file paths absolute
  std::uint64_t seed = 1;     ///< planner and sensor-noise seed
  std::vector<Vec2> goals;    ///< the goal sequence driven (--goals may override the world's)
  EpisodeOptions options;     ///< every effective option (EpisodeOptions::VisitFields)
};

/// The source with every file or folder it names made absolute (a regular file wins over a
/// built-in name, as in worlds::LoadWorld; a name that is no file stays as it is).
worlds::WorldSource AbsoluteWorldSource(worlds::WorldSource source);

class RunFolder {
 public:
  explicit RunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path File(const char* name) const { return dir_ / name; }

  /// Creates the folder and checks it is writable, then removes the files an earlier run left
  /// in it (only fpas's own file names, only regular files), so nothing stale is ever taken for
  /// this run's output. Call after every input check, before the run.
  void PrepareForRun() const;
  /// Throws InputError when any of the run's file names in the folder is taken by something that
  /// is not a regular file (a directory, a device, a link): called before PrepareForRun touches it.
  void CheckRunFilesReplaceable() const;

  void WriteDescription(const RunDescription& run) const;
  /// metrics.json, trajectory.csv, graph.json and planner_trace.csv, each written atomically.
  void WriteResult(const EpisodeResult& result) const;

  /// run.json; nullopt for a folder written before run.json existed. InputError naming the file
  /// and field for a malformed one. Without `with_options` the options are left at their
  /// defaults (and not checked): enough to find the world, from any fpas version.
  std::optional<RunDescription> ReadDescription(bool with_options = true) const;
  /// metrics.json; InputError naming the file and field on any problem.
  MetricsRecord ReadMetrics() const;
  std::vector<TrajectorySample> ReadTrajectory() const;

 private:
  std::filesystem::path dir_;
};

/// The world a run drove in, with the goals it was given: from run.json (importer options
/// included), or for a folder from before run.json from metrics.json (the world as named, from
/// the current directory; *note then says that importer options are unknown).
worlds::WorldSpec LoadWorldOfRun(const RunFolder& folder, std::string* note);

}  // namespace fpas::app::records
