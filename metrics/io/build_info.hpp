#pragma once

#include <string>

#include "metrics/io/host_info.hpp"

namespace peacock::metrics {

/// Reproducibility facts of this build.
struct BuildInfo {
  std::string git_commit;
  std::string compiler;
  std::string build_type;
  std::string libraries;
  HostInfo host;  // the machine of this run: recorded, never an input (docs/determinism.md
                  // "Determinism")
};

BuildInfo currentBuildInfo();

}  // namespace peacock::metrics
