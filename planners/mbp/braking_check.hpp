#pragma once

#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/motion_primitive.hpp"
#include "planners/mbp/vehicle_check.hpp"

namespace peacock::planners {

/// MBP's braking-safety test (mbtree.cpp predict_hit): from `from`, brake at constant
/// `deceleration` against the velocity to rest, checking the state every `step` seconds and
/// at rest; safe iff every checked state is free (occupied, unknown or outside the boxes fail).
/// MBP then tries 8 sideways escape manoeuvres before giving up; they are not reproduced
/// (README). `checks`, if given, is increased per state checked.
bool brakingSafe(const LocalCells& cells, const VehicleCheck& check, const PrimitiveState& from,
                 double deceleration, double step, std::uint64_t* checks = nullptr);

}  // namespace peacock::planners
