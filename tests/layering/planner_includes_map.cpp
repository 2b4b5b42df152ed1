// Builds: a planner may include the map, its own interface and the sensors' settings (the
// control for the refused probes beside it: the probe mechanism itself compiles).
#include "env/map/occupancy_map.hpp"
#include "env/sensor_params/depth_camera_params.hpp"
#include "planners/planner.hpp"

int layeringProbe() { return peacock::env::DepthCameraParams{}.width; }
