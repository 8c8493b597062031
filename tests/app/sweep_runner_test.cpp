// The sweep runner against a stand-in for `fpas run` (tests/fixtures/bench/fake_fpas.sh) that
// ends in every way an episode can: success, goals not reached, a crash, a hang, bad input, no
// metrics, someone else's metrics. Also the process group kill and Ctrl-C.
#include "fpas/app/sweep/sweep_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "fpas/app/sweep/child_process.h"
#include "fpas/app/sweep/episode_status.h"
#include "fpas/app/sweep/sweep.h"
#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app::sweep {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kFake = fs::path(FPAS_SOURCE_DIR) / "tests/fixtures/bench/fake_fpas.sh";

class SweepRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fpas-sweep-test-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    options_.sweep_dir = dir_;
    options_.executable = kFake;
    options_.jobs = 3;
    options_.timeout_s = 1.0;
  }
  void TearDown() override { fs::remove_all(dir_); }

  EpisodeStatusRecord Status(const SweepEpisode& e) const {
    std::string problem;
    const std::optional<EpisodeStatusRecord> s = ReadStatusFile(EpisodeDirectory(dir_, e) / "status.json", &problem);
    EXPECT_TRUE(s) << problem;
    return s.value_or(EpisodeStatusRecord{});
  }
  bool HasMetrics(const SweepEpisode& e) const { return fs::exists(EpisodeDirectory(dir_, e) / "metrics.json"); }

  fs::path dir_;
  SweepOptions options_;
};

/// A process that exists and is not a zombie (an orphaned zombie waits for whoever reaps for
/// init in this container; it runs no more).
bool IsRunning(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

/// Records the events, optionally stopping the sweep the way Ctrl-C does when an episode starts.
class Recorder : public SweepObserver {
 public:
  explicit Recorder(bool interrupt_on_start = false) : interrupt_on_start_(interrupt_on_start) {}
  void OnSweepStart(const SweepProgress& p) override { skipped_at_start = p.skipped; }
  void OnEpisodeStart(const SweepEpisode& e, const SweepProgress&) override {
    started.push_back(e.seed);
    // Directed at this thread, which blocks SIGINT while the sweep runs: it stays pending until
    // the sweep's sigtimedwait takes it, exactly as a terminal's Ctrl-C would be.
    if (interrupt_on_start_) pthread_kill(pthread_self(), SIGINT);
  }
  void OnEpisodeEnd(const SweepEpisode&, const EpisodeStatusRecord& s, const SweepProgress& p) override {
    outcomes.push_back(s.outcome);
    last = p;
  }
  std::size_t skipped_at_start = 0;
  std::vector<std::uint64_t> started;
  std::vector<EpisodeOutcome> outcomes;
  SweepProgress last;

 private:
  bool interrupt_on_start_;
};

TEST_F(SweepRunnerTest, RecordsEveryWayAnEpisodeEndsAndGoesOn) {
  const std::vector<SweepEpisode> episodes = MakeEpisodeList({"forest"}, {"fpas"}, 7);
  Recorder recorder;
  const Stopwatch clock;
  const SweepSummary summary = RunSweep(episodes, options_, &recorder);
  EXPECT_LT(clock.ElapsedSeconds(), 10.0) << "the hanging episode is killed at its 1 s timeout";
  EXPECT_EQ(summary.interrupt_signal, 0);
  EXPECT_EQ(summary.progress.total, 7u);
  EXPECT_EQ(summary.progress.completed, 2u);
  EXPECT_EQ(summary.progress.failed, 5u);
  EXPECT_EQ(recorder.outcomes.size(), 7u);

  // Seeds 1 and 2 completed (exit 1 with metrics is a valid result: a goal not reached).
  EXPECT_EQ(Status(episodes[0]).outcome, EpisodeOutcome::kCompleted);
  EXPECT_EQ(Status(episodes[0]).reason, "all goals reached");
  EXPECT_EQ(Status(episodes[0]).exit_code, 0);
  EXPECT_EQ(Status(episodes[1]).outcome, EpisodeOutcome::kCompleted);
  EXPECT_EQ(Status(episodes[1]).reason, "goal 2 unreachable");
  EXPECT_EQ(Status(episodes[1]).exit_code, 1);
  EXPECT_TRUE(HasMetrics(episodes[0]) && HasMetrics(episodes[1]));

  const EpisodeStatusRecord crashed = Status(episodes[2]);
  EXPECT_EQ(crashed.outcome, EpisodeOutcome::kFailed);
  EXPECT_EQ(crashed.term_signal, SIGSEGV);
  EXPECT_THAT(crashed.reason, HasSubstr("killed by signal 11"));

  const EpisodeStatusRecord hung = Status(episodes[3]);
  EXPECT_EQ(hung.outcome, EpisodeOutcome::kFailed);
  EXPECT_TRUE(hung.timed_out);
  EXPECT_EQ(hung.term_signal, SIGKILL);
  EXPECT_EQ(hung.reason, "timed out after 1 s of wall time (process group killed)");
  EXPECT_FALSE(fs::exists(EpisodeDirectory(dir_, episodes[3]) / "metrics.json.partial"))
      << "no half-written metrics left";
  // Its child (same process group) died with it.
  pid_t child = 0;
  std::ifstream(EpisodeDirectory(dir_, episodes[3]) / "child.pid") >> child;
  ASSERT_GT(child, 0);
  bool child_gone = false;
  for (int k = 0; k < 100 && !child_gone; ++k) {
    child_gone = !IsRunning(child);
    if (!child_gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(child_gone) << "the episode's child " << child << " survived the group kill";

  const EpisodeStatusRecord bad_input = Status(episodes[4]);
  EXPECT_EQ(bad_input.exit_code, 2);
  EXPECT_EQ(bad_input.reason, "exit code 2; last log line: fpas: error: --world: the fake cannot load it");
  EXPECT_EQ(Status(episodes[5]).reason, "exit code 1 without a complete metrics.json");
  EXPECT_THAT(Status(episodes[6]).reason,
              HasSubstr("metrics.json is wrong: it records world 'forest', planner 'fpas', seed 99"));
  for (std::size_t k = 2; k < 7; ++k) EXPECT_FALSE(HasMetrics(episodes[k])) << "a failed episode never looks complete";

  // The episode's own output went to run.log, and status.json names the command.
  std::ifstream log(EpisodeDirectory(dir_, episodes[0]) / "run.log");
  std::string first_line;
  std::getline(log, first_line);
  EXPECT_EQ(first_line, "fake fpas run: world forest seed 1 planner fpas seed 1 budget default");
  EXPECT_EQ(Status(episodes[0]).command, EpisodeCommand(episodes[0], [&] {
              SweepOptions o = options_;
              o.executable_name = fs::canonical(kFake).string();
              return o;
            }()));
}

TEST_F(SweepRunnerTest, ResumeSkipsCompleteEpisodesAndRerunsFailedOnes) {
  const std::vector<SweepEpisode> episodes = MakeEpisodeList({"forest"}, {"fpas"}, 3);
  RunSweep(episodes, options_);
  Recorder again;
  const SweepSummary summary = RunSweep(episodes, options_, &again);
  EXPECT_EQ(again.skipped_at_start, 2u);
  EXPECT_EQ(summary.progress.skipped, 2u);
  EXPECT_EQ(again.started, std::vector<std::uint64_t>{3}) << "only the crashed episode runs again";
  EXPECT_EQ(summary.progress.failed, 1u);
}

TEST_F(SweepRunnerTest, RefusesAFolderOfAnotherSweep) {
  const std::vector<SweepEpisode> episodes = MakeEpisodeList({"forest"}, {"fpas"}, 1);
  RunSweep(episodes, options_);
  options_.world_seed = 2;
  try {
    RunSweep(episodes, options_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("forest/fpas/seed-1/metrics.json' does not belong to this sweep: it is from world seed 1, "
                          "this sweep uses --world-seed 2"));
  }
}

TEST_F(SweepRunnerTest, BadOptionsAreInputErrors) {
  const std::vector<SweepEpisode> episodes = MakeEpisodeList({"forest"}, {"fpas"}, 1);
  options_.jobs = 0;
  EXPECT_THROW(PlanSweep(episodes, options_), InputError);
  options_.jobs = 1;
  options_.timeout_s = -1;
  EXPECT_THROW(PlanSweep(episodes, options_), InputError);
}

TEST_F(SweepRunnerTest, InterruptKillsRunningEpisodesAndStartsNoMore) {
  // Seed 4 hangs; the interrupt arrives as it starts. No timeout: only the interrupt can end it.
  std::vector<SweepEpisode> episodes = MakeEpisodeList({"forest"}, {"fpas"}, 4);
  episodes.erase(episodes.begin(), episodes.begin() + 3);
  episodes.push_back({"forest", "fpas", 1, 99});
  options_.jobs = 1;
  options_.timeout_s = 0.0;
  Recorder recorder(/*interrupt_on_start=*/true);
  const Stopwatch clock;
  const SweepSummary summary = RunSweep(episodes, options_, &recorder);
  EXPECT_LT(clock.ElapsedSeconds(), 5.0);
  EXPECT_EQ(summary.interrupt_signal, SIGINT);
  EXPECT_EQ(recorder.started, std::vector<std::uint64_t>{4}) << "nothing starts after the interrupt";
  const EpisodeStatusRecord s = Status(episodes[0]);
  EXPECT_EQ(s.outcome, EpisodeOutcome::kInterrupted);
  EXPECT_EQ(s.reason, "interrupted: the sweep received SIGINT and killed it");
  EXPECT_FALSE(fs::exists(EpisodeDirectory(dir_, episodes[0]) / "metrics.json.partial"));
  EXPECT_FALSE(HasMetrics(episodes[0]));
  // The signal mask is restored: SIGINT is no longer blocked here.
  sigset_t mask;
  pthread_sigmask(SIG_SETMASK, nullptr, &mask);
  EXPECT_EQ(sigismember(&mask, SIGINT), 0);
}

TEST(ChildProcess, DescribesHowAChildEnded) {
  const fs::path log = fs::temp_directory_path() / ("fpas-child-test-" + std::to_string(getpid()) + ".log");
  ChildProcess ok = ChildProcess::Spawn({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, log);
  const ExitStatus status = ok.Wait();
  EXPECT_TRUE(status.exited);
  EXPECT_EQ(status.exit_code, 3);
  EXPECT_EQ(Describe(status), "exit code 3");
  std::ifstream in(log);
  std::string a, b;
  in >> a >> b;
  EXPECT_EQ(a + " " + b, "out err") << "stdout and stderr both go to the log";
  fs::remove(log);
  EXPECT_EQ(Describe({false, 0, SIGKILL}), "killed by signal 9 (Killed)");
  EXPECT_THROW(ChildProcess::Spawn({"/nonexistent/fpas"}, "/dev/null"), std::system_error);
}

}  // namespace
}  // namespace fpas::app::sweep
