#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace peacock::bench {

/// argv[0] of startChild could not be executed.
class ChildStartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file `name` runs as: a path (with a slash) to an executable regular file, or the first
/// such file of that name on PATH. "" when there is none.
std::string findExecutable(const std::string& name);

/// How a child process ended.
struct ChildExit {
  bool signaled = false;  // killed by a signal (signal), else exited (exit_code)
  int signal = 0;
  int exit_code = 0;
  std::string describe() const;  // "exit code 1", "signal 11 (Segmentation fault)"
};

/// Starts argv[0] (searched in PATH when it has no slash) with argv, stdout and stderr to
/// log_file (appended; empty: inherited). The child is the leader of a new process group (so
/// killGroup() ends it and everything it starts) and is SIGKILLed by the kernel if this
/// process dies first (PR_SET_PDEATHSIG), so a killed suite leaves no orphan episodes.
/// Throws std::runtime_error when the process cannot be started, ChildStartError when
/// argv[0] cannot be executed (not found, not executable: the exec's errno, not an exit code
/// 127 that a program of that name could also return).
pid_t startChild(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

/// The child's exit if it has ended (reaps it), without waiting.
std::optional<ChildExit> pollChild(pid_t pid);

/// Waits for the child to end (reaps it).
ChildExit waitChild(pid_t pid);

/// SIGKILL to the child's whole process group.
void killGroup(pid_t pid);

/// This program's own executable (/proc/self/exe).
std::string selfExecutable();

}  // namespace peacock::bench
