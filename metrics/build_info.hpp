#pragma once

#include <string>

namespace peacock::metrics {

/// Reproducibility facts of this build.
struct BuildInfo {
  std::string git_commit;
  std::string compiler;
  std::string build_type;
  std::string libraries;
};

BuildInfo currentBuildInfo();

}  // namespace peacock::metrics
