#include "fpas/app/sweep/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <system_error>
#include <utility>

extern char** environ;

namespace fpas::app::sweep {

namespace {

ExitStatus FromWaitStatus(int status) {
  ExitStatus result;
  if (WIFEXITED(status)) {
    result.exited = true;
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.term_signal = WTERMSIG(status);
  }
  return result;
}

/// posix_spawn's attribute and file-action objects, released on every path out.
struct SpawnSetup {
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

void Check(int error, const char* what) {
  if (error != 0) throw std::system_error(error, std::generic_category(), what);
}

}  // namespace

std::string Describe(const ExitStatus& status) {
  if (status.exited) return "exit code " + std::to_string(status.exit_code);
  const char* name = strsignal(status.term_signal);
  return "killed by signal " + std::to_string(status.term_signal) +
         (name ? std::string(" (") + name + ")" : std::string());
}

ChildProcess ChildProcess::Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
                                 const std::filesystem::path& executable) {
  if (argv.empty()) throw std::system_error(EINVAL, std::generic_category(), "spawn: empty argv");
  SpawnSetup setup;
  // Own process group (pgid = child pid); signals the parent blocks or catches back to default
  // and unblocked, so a timeout's SIGKILL and a plain SIGTERM both work on the child.
  sigset_t no_signals, default_signals;
  sigemptyset(&no_signals);
  sigemptyset(&default_signals);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGCHLD, SIGPIPE, SIGQUIT}) sigaddset(&default_signals, s);
  Check(posix_spawnattr_setflags(&setup.attributes,
                                 POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF),
        "posix_spawnattr_setflags");
  Check(posix_spawnattr_setpgroup(&setup.attributes, 0), "posix_spawnattr_setpgroup");
  Check(posix_spawnattr_setsigmask(&setup.attributes, &no_signals), "posix_spawnattr_setsigmask");
  Check(posix_spawnattr_setsigdefault(&setup.attributes, &default_signals), "posix_spawnattr_setsigdefault");
  Check(posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0), "stdin");
  Check(posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644),
        "stdout");
  Check(posix_spawn_file_actions_adddup2(&setup.actions, STDOUT_FILENO, STDERR_FILENO), "stderr");

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string path = executable.empty() ? argv.front() : executable.string();
  pid_t pid = -1;
  const int error = posix_spawn(&pid, path.c_str(), &setup.actions, &setup.attributes, args.data(), environ);
  if (error != 0)
    throw std::system_error(error, std::generic_category(),
                            "cannot start '" + path + "' (log " + log_file.string() + ")");
  return ChildProcess(pid);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(std::exchange(other.pid_, -1)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    KillAndReap();
    pid_ = std::exchange(other.pid_, -1);
  }
  return *this;
}

ChildProcess::~ChildProcess() { KillAndReap(); }

void ChildProcess::KillAndReap() noexcept {
  if (pid_ <= 0) return;
  KillGroup();
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

void ChildProcess::KillGroup() {
  // The group outlives the child only until it is reaped (a zombie keeps its pid), so killing
  // an unreaped child's group never hits a reused id.
  if (pid_ > 0) killpg(pid_, SIGKILL);
}

std::optional<ExitStatus> ChildProcess::TryReap() {
  if (pid_ <= 0) return std::nullopt;
  int status = 0;
  pid_t done = 0;
  do {
    done = waitpid(pid_, &status, WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return std::nullopt;
  if (done < 0) throw std::system_error(errno, std::generic_category(), "waitpid");
  pid_ = -1;
  return FromWaitStatus(status);
}

ExitStatus ChildProcess::Wait() {
  // Never waitpid(-1): that would reap some other child of this process.
  if (pid_ <= 0) throw std::system_error(ECHILD, std::generic_category(), "wait on a child already reaped");
  int status = 0;
  pid_t done = 0;
  do {
    done = waitpid(pid_, &status, 0);
  } while (done < 0 && errno == EINTR);
  if (done < 0) throw std::system_error(errno, std::generic_category(), "waitpid");
  pid_ = -1;
  return FromWaitStatus(status);
}

}  // namespace fpas::app::sweep
