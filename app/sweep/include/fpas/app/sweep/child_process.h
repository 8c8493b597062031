#pragma once
// One child process in its own process group, started with posix_spawn (no shell), its stdout and
// stderr going to a log file, stdin from /dev/null. The group lets the sweep kill an episode and
// anything it started in one call, and keeps a terminal's Ctrl-C away from the children: only the
// sweep sees it and decides what to kill.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fpas::app::sweep {

/// How a child ended.
struct ExitStatus {
  bool exited = false;  ///< normal exit (exit_code valid); otherwise killed by term_signal
  int exit_code = 0;
  int term_signal = 0;
};
/// "exit code 3" or "killed by signal 11 (Segmentation fault)".
std::string Describe(const ExitStatus& status);

class ChildProcess {
 public:
  /// Starts argv[0] (a path, not looked up in PATH) with the rest as arguments; the log file is
  /// created or truncated. `executable`, when not empty, is what is executed instead of argv[0]
  /// (argv[0] stays what the child sees). Throws std::system_error when the spawn fails.
  static ChildProcess Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
                            const std::filesystem::path& executable = {});

  /// No process (pid -1), e.g. a slot not yet started.
  ChildProcess() = default;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// A child still running here is killed and reaped: no orphan outlives its owner.
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  /// SIGKILL to the child's whole process group (no-op once reaped).
  void KillGroup();
  /// The exit status if the child has ended (reaps it), nullopt while it runs.
  std::optional<ExitStatus> TryReap();
  /// Blocks until the child ends.
  ExitStatus Wait();

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  void KillAndReap() noexcept;
  pid_t pid_ = -1;  ///< -1 once reaped (or moved from)
};

}  // namespace fpas::app::sweep
