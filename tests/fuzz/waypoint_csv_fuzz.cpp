// libFuzzer target: the `fly --waypoints` CSV (env::loadWaypoints, through a temporary file
// per input), and for an accepted file the path `fly` flies (env::waypointTrajectory at the
// default 2 m/s). Built with -DPEACOCK_FUZZ=ON (clang); see docs/bad_input.md "Bad input and
// resource limits". Any outcome but a finite path or an env::InputError is a finding: a path whose
// start or end is not finite aborts, so libFuzzer keeps the input.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/trajectory/waypoint_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("peacock_fuzz_waypoints_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto points = peacock::env::loadWaypoints(file);
    const peacock::env::Trajectory path = peacock::env::waypointTrajectory(points, 2.0);
    if (!std::isfinite(path.duration()) || !path.sample(0.0).position.allFinite() ||
        !path.sample(path.duration()).position.allFinite())
      std::abort();
  } catch (const peacock::env::InputError&) {
  }
  return 0;
}
