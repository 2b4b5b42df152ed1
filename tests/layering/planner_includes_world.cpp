// Refused: a planner cannot read the ground truth.
#include "env/world/world.hpp"
