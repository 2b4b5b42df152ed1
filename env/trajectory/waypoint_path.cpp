#include "env/trajectory/waypoint_path.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/trajectory/min_snap.hpp"

namespace peacock::env {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

// A decimal number filling the whole cell; subnormal values such as 1e-320 are numbers too.
bool parseNumber(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && std::isfinite(value);
}

}  // namespace

std::vector<Eigen::Vector3d> loadWaypoints(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string(), 0, "", "file not found or not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > limits::kMaxWaypointFileBytes) {
    throw InputError(
        file.string(), 0, "",
        "expected a waypoint file of at most 16 MiB, got " + std::to_string(bytes) + " bytes");
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "", "file not found or unreadable");
  std::vector<Eigen::Vector3d> points;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    if (points.empty() && (line == "x,y,z" || line == "x, y, z")) continue;
    std::stringstream fields(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(fields, cell, ',')) {
      cell = trimmed(cell);
      double value = 0.0;
      if (!parseNumber(cell, value)) {
        throw InputError(file.string(), number, "waypoint",
                         "expected a finite number, got '" + cell + "'");
      }
      if (std::abs(value) > limits::kMaxWaypointCoordinate) {
        throw InputError(file.string(), number, "waypoint",
                         "expected coordinates within +-1e6 m, got '" + cell + "'");
      }
      values.push_back(value);
    }
    if (values.size() != 3) {
      throw InputError(
          file.string(), number, "waypoint",
          "expected three comma-separated numbers x,y,z, got " + std::to_string(values.size()));
    }
    points.emplace_back(values[0], values[1], values[2]);
  }
  if (points.size() < 2) {
    throw InputError(file.string(), number, "waypoint", "expected at least two waypoints");
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - points[i - 1]).norm() < 1e-6) {
      throw InputError(
          file.string(), 0, "waypoint",
          "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
    }
  }
  return points;
}

Trajectory waypointTrajectory(const std::vector<Eigen::Vector3d>& waypoints, double speed) {
  if (waypoints.size() < 2) throw std::invalid_argument("waypointTrajectory: need two points");
  if (!(speed > 0.0)) throw std::invalid_argument("waypointTrajectory: speed must be > 0");
  const std::size_t n = waypoints.size();
  std::vector<Eigen::Vector3d> velocities(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector3d in = (waypoints[i] - waypoints[i - 1]).normalized();
    const Eigen::Vector3d out = (waypoints[i + 1] - waypoints[i]).normalized();
    const Eigen::Vector3d bisector = in + out;
    // A full reversal has no bisector: stop there.
    if (bisector.norm() > 1e-6) velocities[i] = speed * bisector.normalized();
  }
  std::vector<PolynomialSegment> segments;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    BoundaryState start;
    start.position = waypoints[i];
    start.velocity = velocities[i];
    BoundaryState end;
    end.position = waypoints[i + 1];
    end.velocity = velocities[i + 1];
    // Rest-to-rest legs need longer than length/speed to keep the peak speed near the cruise
    // speed (a degree-7 rest-to-rest profile peaks at 35/16 of its mean speed).
    const double length = (waypoints[i + 1] - waypoints[i]).norm();
    const bool starts_at_rest = start.velocity.isZero();
    const bool ends_at_rest = end.velocity.isZero();
    const double stretch = starts_at_rest && ends_at_rest     ? 35.0 / 16.0
                           : (starts_at_rest || ends_at_rest) ? 1.5
                                                              : 1.0;
    segments.push_back(minSnapSegment(start, end, stretch * length / speed));
  }
  return Trajectory(std::move(segments));
}

}  // namespace peacock::env
