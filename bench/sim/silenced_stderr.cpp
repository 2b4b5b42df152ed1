#include "bench/sim/silenced_stderr.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace peacock::bench {

SilencedStderr::SilencedStderr() {
  std::cerr.flush();
  std::fflush(stderr);
  const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  saved_ = dup(STDERR_FILENO);
  if (saved_ >= 0) dup2(null, STDERR_FILENO);
  close(null);
}

SilencedStderr::~SilencedStderr() {
  if (saved_ < 0) return;
  std::cerr.flush();
  std::fflush(stderr);
  dup2(saved_, STDERR_FILENO);
  close(saved_);
}

}  // namespace peacock::bench
