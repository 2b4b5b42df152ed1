#include "bench/simulated_world.hpp"

#include <gtest/gtest.h>

#include "env/input_error.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::TempScenario;

TEST(SimulatedWorld, LoadsShapesAndTrueFreeVolume) {
  const TempScenario file;
  const SimulatedWorld world = loadSimulatedWorld(env::loadScenario(file.path()));
  EXPECT_EQ(world.world.shapes.size(), 2u);
  // Bounds 20 x 20 x 8 m; the wall occupies x in [9.6, 10.4] (0.8 x 20 x 8 inside the
  // bounds) and the ground the bottom 0.05 m. At 0.5 m cells the wall covers the two cell
  // columns whose centres are 9.75 and 10.25, and the ground no cell centre.
  EXPECT_DOUBLE_EQ(world.true_free_volume_m3, 20.0 * 20.0 * 8.0 - 1.0 * 20.0 * 8.0);
}

TEST(SimulatedWorld, StartInsideAnObstacleIsAnInputError) {
  const TempScenario file;
  env::Scenario scenario = env::loadScenario(file.path());
  scenario.start_position = {10, 0, 0.5};
  try {
    loadSimulatedWorld(scenario);
    FAIL() << "expected an InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "start.position");
    EXPECT_NE(std::string(e.what()).find("wall"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace peacock::bench
