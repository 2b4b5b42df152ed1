#pragma once

#include "env/trajectory.hpp"

namespace peacock::planners {

/// The part of trajectory after time `from`, as a trajectory whose t = 0 is `from`: the
/// segment containing `from` is re-expanded about its local time there (a Taylor shift of its
/// position and yaw polynomials), later segments are kept as they are. A receding-horizon
/// planner that keeps its plan hands this back. Empty when less than 1e-6 s remains.
env::Trajectory trajectoryTail(const env::Trajectory& trajectory, double from);

}  // namespace peacock::planners
