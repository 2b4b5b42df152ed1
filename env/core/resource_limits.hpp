#pragma once

#include <cstdint>

// Upper (and a few lower) bounds on every input size that drives memory or time. Inputs past
// them are refused as env::InputError (exit 2) before anything is allocated, naming the field,
// the value and the limit. docs/bad_input.md lists them with their
// reasons; each is far above what the shipped scenarios use.
namespace peacock::env::limits {

// Camera. One Embree ray per decimated pixel per frame.
inline constexpr int kMaxCameraSide = 16384;      // pixels, camera.width and camera.height
inline constexpr double kMaxCameraRate = 1000.0;  // Hz, camera.rate_hz
inline constexpr double kMinSensorRate = 0.1;     // Hz, camera and LiDAR rate_hz: a frame per 10 s
inline constexpr double kMaxRaysPerSecond = 2e7;  // decimated rays x rate (paper: 1.92e5)
inline constexpr double kMaxMountOffset = 10.0;   // m, |camera.mount_translation|

// Map. OctoMap addresses 2^15 cells on either side of the origin per axis; the free-volume
// reference visits every cell of map_bounds.
inline constexpr double kOctomapHalfRangeCells = 32768.0;
inline constexpr double kMaxMapCells = 1073741824.0;  // 2^30 cells of map_bounds at resolution

// Vehicle and episode.
inline constexpr double kMaxVehicleRadius = 10.0;         // m, vehicle.radius
inline constexpr double kMaxVehicleSpeed = 100.0;         // m/s, vehicle.max_speed
inline constexpr double kMaxVehicleAcceleration = 100.0;  // m/s^2, vehicle.max_acceleration
inline constexpr double kMaxYawRateDeg = 3600.0;          // deg/s, vehicle.max_yaw_rate_deg
inline constexpr double kMinPhysicsStep = 1e-5;           // s, vehicle.physics_step
inline constexpr double kMaxTimeLimit = 86400.0;          // s, time_limit (one day of flight)
inline constexpr double kMaxPhysicsSteps = 1e8;           // time_limit / physics_step
// s: the take-off climb may last as long as the time limit, or this long when that is shorter
// (short test episodes still take off to 2 m).
inline constexpr double kMinTakeoffAllowance = 30.0;

// SDF worlds, counted over the document and every include before sdformat loads it (sdformat
// needs about 2.4 MB per model and 170 kB per collision while loading).
inline constexpr int kMaxWorldModels = 400;  // 960 MB by the estimate below
inline constexpr int kMaxWorldCollisions = 5000;
inline constexpr int kMaxIncludeDepth = 16;
inline constexpr std::uintmax_t kMaxWorldFileBytes = 64ull << 20;
// m: every collision's position in the world and every size (box side, radius, length, plane
// side, a mesh vertex from its origin). Embree casts in single precision, which resolves 8 mm
// at 1e5 m; FCL and the floods meet infinities beyond (a pose of 1e200 m crashed an episode).
inline constexpr double kMaxWorldCoordinate = 1e5;

// YAML files (scenario, planner parameters, suite, claims, plan snapshot): yaml-cpp holds
// about 100-150 bytes per input byte as nodes (a 12 MB scenario took 1.7 GB).
inline constexpr std::uintmax_t kMaxYamlFileBytes = 1ull << 20;
inline constexpr int kMaxFlightVolumeBoxes = 1000;  // scenario flight_volume entries
// sdformat's estimated peak while loading a world, from the census (2.4 MB per model and
// 170 kB per collision): 499 models of 10 collisions each, inside both counts, took 2.0 GB.
inline constexpr double kSdformatBytesPerModel = 2.4e6;
inline constexpr double kSdformatBytesPerCollision = 1.7e5;
inline constexpr double kMaxWorldLoadBytes = 1e9;

// Command line and small input files.
inline constexpr std::uintmax_t kMaxWaypointFileBytes = 16ull << 20;
inline constexpr double kMaxWaypointCoordinate = 1e6;  // m, |x|, |y|, |z| of a waypoint
inline constexpr double kMinFlySpeed = 0.01;           // m/s, fly --speed
inline constexpr double kMaxFlySpeed = 100.0;          // m/s, fly --speed
inline constexpr int kMaxSuiteSeeds = 100000;          // a suite file's seeds
inline constexpr int kMaxSuiteEpisodes = 100000;       // a suite file's expanded grid

}  // namespace peacock::env::limits
