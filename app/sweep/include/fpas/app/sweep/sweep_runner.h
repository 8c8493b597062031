#pragma once
// Runs the episodes of a sweep, each as its own `fpas run` process (crash isolation), up to
// `jobs` at a time, with a wall-clock timeout per episode, resumable, stoppable with Ctrl-C.
//
// Per episode folder (DIR/<world>/<planner>/seed-<S>): run.log (the process's stdout + stderr),
// the run's own metrics.json / trajectory.csv / graph.json, and status.json (how the process
// ended, written by the sweep). An episode counts as complete only when its process exited with
// 0 or 1 (1: it ran but did not reach every goal) and left a complete metrics.json; anything else
// (a signal, a timeout, another exit code, no metrics) is recorded as failed with its reason, any
// metrics.json it left is removed (so a resume reruns it and no report counts it), and the sweep
// goes on. A folder that already holds a complete metrics.json for the episode is skipped.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fpas/app/sweep/episode_status.h"
#include "fpas/app/sweep/sweep.h"

namespace fpas::app::sweep {

struct SweepOptions {
  std::filesystem::path sweep_dir;
  /// What each episode executes: the running fpas binary itself (the kernel's link, so even a
  /// binary rebuilt mid-sweep keeps the sweep on one version). Tests put a stand-in here.
  std::filesystem::path executable = "/proc/self/exe";
  /// argv[0] of the episodes and what status.json shows; empty: the resolved executable path.
  std::string executable_name;
  std::uint64_t world_seed = 1;
  int jobs = 1;
  /// Wall-clock limit per episode; when it passes the episode's process group is killed. 0: none.
  double timeout_s = 0.0;
  /// Passed on as `run --max-sim-time` when > 0 (0: the run's own budget).
  double max_sim_time_s = 0.0;
  /// Appended to every episode's `fpas run` command (fpas bench --run-args).
  std::vector<std::string> extra_run_args;
  /// World label -> what its episodes pass as `run --world` (DIR/worlds/<label>.yaml for a world
  /// file or suite entry, fpas/app/sweep/suite.h); a world not listed is passed as it is named.
  std::map<std::string, std::string> world_files;
};

struct SweepProgress {
  std::size_t total = 0;      ///< episodes in this (shard of the) sweep
  std::size_t skipped = 0;    ///< already complete when the sweep started
  std::size_t completed = 0;  ///< completed in this sweep
  std::size_t failed = 0;     ///< failed in this sweep
  std::size_t running = 0;
  double elapsed_s = 0.0;
  double eta_s = -1.0;  ///< estimated wall time to the end; < 0 while unknown
  std::size_t done() const { return skipped + completed + failed; }
};

/// Receives the sweep's events (the CLI draws a progress bar or prints log lines).
class SweepObserver {
 public:
  virtual ~SweepObserver() = default;
  virtual void OnSweepStart(const SweepProgress& /*progress*/) {}
  virtual void OnEpisodeStart(const SweepEpisode& /*episode*/, const SweepProgress& /*progress*/) {}
  virtual void OnEpisodeEnd(const SweepEpisode& /*episode*/, const EpisodeStatusRecord& /*status*/,
                            const SweepProgress& /*progress*/) {}
  /// A few times a second while episodes run.
  virtual void OnTick(const SweepProgress& /*progress*/) {}
};

struct SweepSummary {
  SweepProgress progress;
  int interrupt_signal = 0;  ///< SIGINT / SIGTERM / SIGHUP that stopped the sweep; 0 if it ran out
  double wall_time_s = 0.0;
};

/// The argv of one episode's process: `<exe> run --world W --world-seed WS --seed S --planner P
/// --out DIR/<world>/<planner>/seed-<S> [--max-sim-time T]`.
std::vector<std::string> EpisodeCommand(const SweepEpisode& episode, const SweepOptions& options);

/// True when the episode folder holds a complete metrics.json of this episode. Throws InputError
/// when the metrics.json there belongs to another episode or world seed (a different sweep in the
/// same folder): mixing them would corrupt the report.
bool HasCompleteMetrics(const SweepEpisode& episode, const SweepOptions& options);

/// What a sweep would do: the episodes still to run, in order, and how many are already complete.
struct SweepPlan {
  std::vector<SweepEpisode> to_run;
  std::size_t already_complete = 0;
};
/// Validates the options (InputError naming --jobs, --timeout, --max-sim-time) and checks every
/// episode folder (HasCompleteMetrics): all the input errors a sweep can meet, before any work.
SweepPlan PlanSweep(const std::vector<SweepEpisode>& episodes, const SweepOptions& options);

/// Runs the sweep (PlanSweep first, so bad input throws before anything starts).
/// Blocks SIGCHLD, SIGINT, SIGTERM and SIGHUP in the calling thread while it runs: on one of the
/// last three it kills every running episode's process group, records them as interrupted, starts
/// nothing more and returns (interrupt_signal set).
SweepSummary RunSweep(const std::vector<SweepEpisode>& episodes, const SweepOptions& options,
                      SweepObserver* observer = nullptr);

/// Now, in UTC, ISO 8601 ("2025-01-31T12:00:00Z"): a date stamp for records, never for logic.
std::string UtcTimestamp();

}  // namespace fpas::app::sweep
