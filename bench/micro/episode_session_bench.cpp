// The C++ side of docs/python.md "Overhead": one planning cycle of one physics step (2 ms,
// a hover reference) through EpisodeSession, the path the Python module's step_segments()
// and a Python planner's cycle take. Run: peacock_microbench
// --benchmark_filter=BM_SessionHoverCycle
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/sim/episode_session.hpp"
#include "env/scenario/scenario.hpp"

namespace {

using peacock::bench::EpisodeSession;
using peacock::bench::SimulatedWorld;

const SimulatedWorld& openField() {
  static const SimulatedWorld world = peacock::bench::loadSimulatedWorld(peacock::env::loadScenario(
      std::filesystem::path(PEACOCK_SOURCE_DIR) / "env/scenarios/open_field.yaml"));
  return world;
}

void BM_SessionHoverCycle(benchmark::State& state) {
  const SimulatedWorld& world = openField();
  EpisodeSession session(world, {}, "python");
  const auto restart = [&] {
    session.reset();
    session.start({world.scenario.max_speed, world.scenario.max_acceleration});
  };
  restart();
  for (auto _ : state) {
    peacock::env::PolynomialSegment hover;
    hover.duration = 10.0;
    hover.coefficients.col(0) = session.state().position;
    session.followTrajectory(peacock::env::Trajectory({hover}), 0.002);
    if (!session.running()) {
      state.PauseTiming();
      restart();
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_SessionHoverCycle);

}  // namespace
