// Refused: env/ is below the planners and cannot include them.
#include "planners/planner.hpp"
