#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "env/scenario/scenario.hpp"
#include "env/trajectory/trajectory.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench::testing {

inline std::filesystem::path testDataDir() {
  return std::filesystem::path(PEACOCK_SOURCE_DIR) / "tests/bench/data";
}

/// A scenario YAML in a fresh temporary folder around the one-wall test world; extra is
/// appended (top-level keys). Removed with the object.
class TempScenario {
 public:
  /// world: a file of tests/bench/data (wall_mesh.world is the same world built of meshes).
  explicit TempScenario(const std::string& extra = "", const std::string& name = "scenario",
                        const std::string& world = "wall.world") {
    dir_ = peacock::testing::uniqueTempPath("peacock_bench_test_" + name);
    std::filesystem::create_directories(dir_);
    path_ = dir_ / "scenario.yaml";
    std::ofstream(path_) << "name: wall_test\n"
                         << "world: " << (testDataDir() / world).string() << "\n"
                         << "map_bounds: {min: [-5, -10, 0], max: [15, 10, 8]}\n"
                         << "goal_region: {min: [-5, 8, 0], max: [15, 10, 8]}\n"
                         << "start: {position: [0, 0, 0.5], yaw_deg: 0}\n"
                         << extra;
  }
  ~TempScenario() { std::filesystem::remove_all(dir_); }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

/// Straight line from `from` at constant velocity for `duration` seconds.
inline env::Trajectory constantVelocity(const Eigen::Vector3d& from,
                                        const Eigen::Vector3d& velocity, double duration) {
  env::PolynomialSegment segment;
  segment.duration = duration;
  segment.coefficients.col(0) = from;
  segment.coefficients.col(1) = velocity;
  return env::Trajectory({segment});
}

}  // namespace peacock::bench::testing
