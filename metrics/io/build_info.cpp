#include <embree3/rtcore_config.h>
#include <fcl/config.h>
#include <yaml-cpp/yaml.h>

#include <ompl/config.h>
#include <sdf/sdf_config.h>
#include <Eigen/Core>
#include <string>

#include "metrics/io/build_info.hpp"
#include "peacock_git_commit.hpp"  // generated at build time (cmake/git_commit.cmake)

namespace peacock::metrics {

BuildInfo currentBuildInfo() {
  BuildInfo info;
  info.git_commit = PEACOCK_GIT_COMMIT;
#if defined(__clang__)
  info.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  info.compiler = "gcc " __VERSION__;
#else
  info.compiler = "unknown";
#endif
#ifdef NDEBUG
  info.build_type = "optimized";
#else
  info.build_type = "debug";
#endif
#if defined(__SANITIZE_ADDRESS__)
  info.build_type += "+asan";
#endif
  info.libraries =
      "eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
      "." + std::to_string(EIGEN_MINOR_VERSION) + ", ompl " + std::to_string(OMPL_MAJOR_VERSION) +
      "." + std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) +
      ", fcl " FCL_VERSION ", sdformat " SDF_VERSION_FULL ", embree " RTC_VERSION_STRING;
  info.host = currentHostInfo();
  return info;
}

}  // namespace peacock::metrics
