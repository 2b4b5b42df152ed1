// Refused: a planner cannot cast rays into the world (the sensors' settings are in
// env/sensor_params, which it may include).
#include "env/sensors/depth_camera.hpp"
