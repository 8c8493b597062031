#include "fpas/app/sweep/sweep_runner.h"

#include "fpas/app/records/run_folder.h"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <optional>
#include <system_error>

#include "fpas/app/sweep/child_process.h"
#include "fpas/app/records/files.h"
#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app::sweep {

namespace {

constexpr const char* kMetricsFile = records::RunFiles::kMetrics;
constexpr const char* kLogFile = kRunLogFile;
/// How often the loop wakes without a signal: redraws the progress line, checks timeouts.
constexpr long kTickNanoseconds = 250'000'000;

/// Blocks the signals the sweep waits for with sigtimedwait, for the sweep's duration.
class ScopedSignalBlock {
 public:
  ScopedSignalBlock() {
    sigemptyset(&set_);
    for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&set_, s);
    pthread_sigmask(SIG_BLOCK, &set_, &previous_);
  }
  ~ScopedSignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  ScopedSignalBlock(const ScopedSignalBlock&) = delete;
  ScopedSignalBlock& operator=(const ScopedSignalBlock&) = delete;
  /// Waits up to one tick; returns the signal taken, or 0.
  int WaitTick() const {
    const timespec tick{0, kTickNanoseconds};
    siginfo_t info;
    const int s = sigtimedwait(&set_, &info, &tick);
    return s < 0 ? 0 : s;  // EAGAIN: the tick passed; EINTR: some other signal
  }

 private:
  sigset_t set_;
  sigset_t previous_;
};

/// The last non-empty line of a log (the run's "fpas: error: ..." for a bad-input exit).
std::string LastLogLine(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  in.seekg(size - tail);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const std::size_t newline = text.find_last_of('\n');
  return newline == std::string::npos ? text : text.substr(newline + 1);
}

/// Whether the metrics.json in dir is a complete record of this episode; *mismatch explains a
/// record of some other episode.
bool MetricsMatch(const SweepEpisode& e, const SweepOptions& options, const std::filesystem::path& file,
                  std::string* mismatch) {
  std::string problem;
  const std::optional<MetricsRecord> m = ReadMetricsFile(file, &problem);
  if (!m) return false;
  if (m->world != e.world || m->planner != e.planner || m->seed != e.seed) {
    *mismatch = "it records world '" + m->world + "', planner '" + m->planner + "', seed " + std::to_string(m->seed);
  } else if (m->world_seed != options.world_seed) {
    *mismatch = "it is from world seed " + std::to_string(m->world_seed) + ", this sweep uses --world-seed " +
                std::to_string(options.world_seed);
  }
  return mismatch->empty();
}

void RemoveIfPresent(const std::filesystem::path& file) {
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
}

/// Leftovers of an unfinished write ("metrics.json.partial", WriteFileAtomically's temporaries).
void RemovePartialFiles(const std::filesystem::path& dir) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".partial") RemoveIfPresent(entry.path());
  }
}

struct RunningEpisode {
  SweepEpisode episode;
  std::filesystem::path dir;
  ChildProcess process;
  Stopwatch clock;
  EpisodeStatusRecord status;
  bool timed_out = false;
  bool interrupted = false;
};

class Sweep {
 public:
  Sweep(const SweepOptions& options, SweepObserver* observer) : options_(options), observer_(observer) {
    if (options_.executable_name.empty()) {
      std::error_code error;
      const std::filesystem::path resolved = std::filesystem::canonical(options_.executable, error);
      options_.executable_name = error ? options_.executable.string() : resolved.string();
    }
  }

  SweepSummary Run(const std::vector<SweepEpisode>& episodes) {
    const SweepPlan plan = PlanSweep(episodes, options_);
    progress_.total = episodes.size();
    progress_.skipped = plan.already_complete;
    pending_.assign(plan.to_run.begin(), plan.to_run.end());
    const ScopedSignalBlock signals;
    if (observer_) observer_->OnSweepStart(Progress());
    while (true) {
      while (interrupt_signal_ == 0 && !pending_.empty() && running_.size() < static_cast<std::size_t>(options_.jobs)) {
        Start(pending_.front());
        pending_.pop_front();
      }
      ReapFinished();
      if (running_.empty() && (pending_.empty() || interrupt_signal_ != 0)) break;
      KillTimedOut();
      if (observer_) observer_->OnTick(Progress());
      const int s = signals.WaitTick();
      if ((s == SIGINT || s == SIGTERM || s == SIGHUP) && interrupt_signal_ == 0) {
        interrupt_signal_ = s;
        for (RunningEpisode& r : running_) {
          r.interrupted = true;
          r.process.KillGroup();
        }
      }
    }
    SweepSummary summary;
    summary.progress = Progress();
    summary.interrupt_signal = interrupt_signal_;
    summary.wall_time_s = clock_.ElapsedSeconds();
    return summary;
  }

 private:
  SweepProgress Progress() const {
    SweepProgress p = progress_;
    p.running = running_.size();
    p.elapsed_s = clock_.ElapsedSeconds();
    const std::size_t finished = p.completed + p.failed;
    if (finished > 0) {
      // Remaining work at the mean episode time so far, shared by the parallel jobs.
      const double mean_s = finished_wall_s_ / static_cast<double>(finished);
      double work_s = mean_s * static_cast<double>(pending_.size());
      for (const RunningEpisode& r : running_) work_s += std::max(0.0, mean_s - r.clock.ElapsedSeconds());
      p.eta_s = work_s / static_cast<double>(std::max(1, options_.jobs));
    }
    return p;
  }

  void Start(const SweepEpisode& e) {
    RunningEpisode r{
        e, EpisodeDirectory(options_.sweep_dir, e), ChildProcess{}, Stopwatch{}, EpisodeStatusRecord{}, false, false};
    r.status.world = e.world;
    r.status.world_seed = options_.world_seed;
    r.status.planner = e.planner;
    r.status.seed = e.seed;
    r.status.started_utc = UtcTimestamp();
    r.status.command = EpisodeCommand(e, options_);
    try {
      PrepareOutputDirectory(r.dir);
      // A previous attempt's verdict and half-written files must not outlive this attempt.
      RemoveIfPresent(r.dir / kStatusFile);
      RemoveIfPresent(r.dir / kMetricsFile);
      RemovePartialFiles(r.dir);
      r.process = ChildProcess::Spawn(r.status.command, r.dir / kLogFile, options_.executable);
    } catch (const std::exception& error) {
      r.status.outcome = EpisodeOutcome::kFailed;
      r.status.reason = std::string("could not start: ") + error.what();
      Record(r);
      return;
    }
    r.clock.Restart();
    running_.push_back(std::move(r));
    if (observer_) observer_->OnEpisodeStart(e, Progress());
  }

  void ReapFinished() {
    for (auto it = running_.begin(); it != running_.end();) {
      const std::optional<ExitStatus> exit = it->process.TryReap();
      if (!exit) {
        ++it;
        continue;
      }
      RunningEpisode r = std::move(*it);
      it = running_.erase(it);
      Conclude(r, *exit);
    }
  }

  void KillTimedOut() {
    if (options_.timeout_s <= 0.0) return;
    for (RunningEpisode& r : running_) {
      if (!r.timed_out && r.clock.ElapsedSeconds() > options_.timeout_s) {
        r.timed_out = true;
        r.process.KillGroup();
      }
    }
  }

  void Conclude(RunningEpisode& r, const ExitStatus& exit) {
    EpisodeStatusRecord& s = r.status;
    s.wall_time_s = r.clock.ElapsedSeconds();
    if (exit.exited) s.exit_code = exit.exit_code;
    if (!exit.exited) s.term_signal = exit.term_signal;
    const std::filesystem::path metrics = r.dir / kMetricsFile;
    std::string mismatch;
    const bool ran_to_the_end = exit.exited && (exit.exit_code == 0 || exit.exit_code == 1);
    if (ran_to_the_end && MetricsMatch(r.episode, options_, metrics, &mismatch)) {
      s.outcome = EpisodeOutcome::kCompleted;
      std::string problem;
      s.reason = ReadMetricsFile(metrics, &problem)->end_reason;
    } else {
      // Killed by the sweep: at its timeout (a failure of the episode) or at an interrupt (not its fault).
      s.timed_out = r.timed_out && !exit.exited;
      s.outcome = r.interrupted && !exit.exited && !s.timed_out ? EpisodeOutcome::kInterrupted : EpisodeOutcome::kFailed;
      if (s.timed_out) {
        s.reason = "timed out after " + NumberArgument(options_.timeout_s) + " s of wall time (process group killed)";
      } else if (s.outcome == EpisodeOutcome::kInterrupted) {
        s.reason =
            std::string("interrupted: the sweep received SIG") + sigabbrev_np(interrupt_signal_) + " and killed it";
      } else if (ran_to_the_end) {
        s.reason = Describe(exit) +
                   (mismatch.empty() ? " without a complete metrics.json" : " but metrics.json is wrong: " + mismatch);
      } else {
        s.reason = Describe(exit);
        const std::string last = LastLogLine(r.dir / kLogFile);
        if (!last.empty()) s.reason += "; last log line: " + last;
      }
      // An episode that did not end cleanly never counts as complete, whatever it wrote.
      RemoveIfPresent(metrics);
      RemovePartialFiles(r.dir);
    }
    Record(r);
  }

  void Record(RunningEpisode& r) {
    if (r.status.outcome == EpisodeOutcome::kCompleted) {
      ++progress_.completed;
    } else if (r.status.outcome == EpisodeOutcome::kFailed) {
      ++progress_.failed;
    }
    finished_wall_s_ += r.status.wall_time_s;
    try {
      WriteFileAtomically(r.dir / kStatusFile, StatusJson(r.status));
    } catch (const InputError&) {
      // The folder became unwritable mid-sweep: the observer still hears of the episode.
    }
    if (observer_) observer_->OnEpisodeEnd(r.episode, r.status, Progress());
  }

  SweepOptions options_;
  SweepObserver* observer_;
  SweepProgress progress_;
  std::deque<SweepEpisode> pending_;
  std::vector<RunningEpisode> running_;
  Stopwatch clock_;
  double finished_wall_s_ = 0.0;
  int interrupt_signal_ = 0;
};

}  // namespace

std::vector<std::string> EpisodeCommand(const SweepEpisode& e, const SweepOptions& options) {
  std::string exe = options.executable_name;
  if (exe.empty()) exe = options.executable.string();
  std::vector<std::string> argv = {exe,
                                   "run",
                                   "--world",
                                   options.world_files.count(e.world) ? options.world_files.at(e.world) : e.world,
                                   "--world-seed",
                                   std::to_string(options.world_seed),
                                   "--seed",
                                   std::to_string(e.seed),
                                   "--planner",
                                   e.planner,
                                   "--out",
                                   EpisodeDirectory(options.sweep_dir, e).string()};
  if (options.max_sim_time_s > 0.0) {
    argv.push_back("--max-sim-time");
    argv.push_back(NumberArgument(options.max_sim_time_s));
  }
  argv.insert(argv.end(), options.extra_run_args.begin(), options.extra_run_args.end());
  return argv;
}

bool HasCompleteMetrics(const SweepEpisode& episode, const SweepOptions& options) {
  const std::filesystem::path file = EpisodeDirectory(options.sweep_dir, episode) / kMetricsFile;
  if (!std::filesystem::exists(file)) return false;
  std::string mismatch;
  const bool complete = MetricsMatch(episode, options, file, &mismatch);
  if (!mismatch.empty()) {
    throw InputError("'" + file.string() + "' does not belong to this sweep: " + mismatch +
                     "; use another --out folder");
  }
  return complete;
}

SweepPlan PlanSweep(const std::vector<SweepEpisode>& episodes, const SweepOptions& options) {
  if (options.jobs < 1) throw InputError("--jobs " + std::to_string(options.jobs) + ": must be at least 1");
  if (!(options.timeout_s >= 0.0))
    throw InputError("--timeout " + NumberArgument(options.timeout_s) + ": must be >= 0 (0: no limit)");
  if (!(options.max_sim_time_s >= 0.0))
    throw InputError("--max-sim-time " + NumberArgument(options.max_sim_time_s) + ": must be >= 0");
  SweepPlan plan;
  for (const SweepEpisode& e : episodes) {
    if (HasCompleteMetrics(e, options)) {
      ++plan.already_complete;
    } else {
      plan.to_run.push_back(e);
    }
  }
  return plan;
}

SweepSummary RunSweep(const std::vector<SweepEpisode>& episodes, const SweepOptions& options, SweepObserver* observer) {
  Sweep sweep(options, observer);
  return sweep.Run(episodes);
}

std::string UtcTimestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace fpas::app::sweep
