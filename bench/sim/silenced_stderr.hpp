#pragma once

namespace peacock::bench {

/// Sends this process's stderr (file descriptor 2) to /dev/null while it lives, for library
/// calls that print progress nobody asked for: Debian's OctoMap writes " done." to stderr on
/// every writeBinary(). Not thread-safe (it swaps the descriptor process-wide); the harness
/// writes results from one thread.
class SilencedStderr {
 public:
  SilencedStderr();
  ~SilencedStderr();
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace peacock::bench
