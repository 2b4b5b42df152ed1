// Refused: metrics/ is below bench/ and cannot include the episode core.
#include "bench/sim/episode_runner.hpp"
