#include "planners/mbp/braking_check.hpp"

namespace peacock::planners {

bool brakingSafe(const LocalCells& cells, const VehicleCheck& check, const PrimitiveState& from,
                 double deceleration, double step, std::uint64_t* checks) {
  const double stop = brakingTime(from, deceleration);
  for (int i = 1;; ++i) {
    const double t = std::min(i * step, stop);
    if (checks) ++*checks;
    if (check.check(cells, brakingPosition(from, deceleration, t)) != Footprint::free) return false;
    if (t >= stop) return true;
  }
}

}  // namespace peacock::planners
