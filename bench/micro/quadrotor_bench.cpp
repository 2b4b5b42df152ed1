// Microbenchmarks of the vehicle model: one physics step (SE(3) controller + RK4) and one
// trajectory sample. Run: peacock_microbench
// --benchmark_filter='BM_(DynamicStep|KinematicStep|TrajectorySample)'
#include <benchmark/benchmark.h>

#include <cmath>

#include "env/trajectory/trajectory.hpp"
#include "env/vehicle/vehicle_simulator.hpp"

namespace {

using peacock::env::PolynomialSegment;
using peacock::env::Trajectory;

// A 4-segment degree-7 trajectory with every coefficient in use (values only need to be
// smooth and bounded over the durations).
Trajectory benchTrajectory() {
  std::vector<PolynomialSegment> segments;
  Eigen::Vector3d start(0, 0, 2);
  for (int i = 0; i < 4; ++i) {
    PolynomialSegment s;
    s.duration = 2.0;
    s.coefficients.col(0) = start;
    s.coefficients.col(1) = Eigen::Vector3d(2.0, 1.0 * i, 0.1);
    for (int k = 2; k < PolynomialSegment::kCoefficients; ++k) {
      s.coefficients.col(k) = Eigen::Vector3d(0.1, -0.05, 0.02) / std::pow(2.0, k);
    }
    segments.push_back(s);
    Eigen::Vector3d end = Eigen::Vector3d::Zero();
    for (int k = 0; k < PolynomialSegment::kCoefficients; ++k) {
      end += s.coefficients.col(k) * std::pow(s.duration, k);
    }
    start = end;
  }
  return Trajectory(segments);
}

void runSteps(benchmark::State& state, peacock::env::VehicleMode mode) {
  const Trajectory trajectory = benchTrajectory();
  peacock::env::VehicleState start;
  start.position = trajectory.sample(0.0).position;
  peacock::env::VehicleSimulator sim(peacock::env::QuadrotorParams{},
                                     peacock::env::ControllerGains{}, mode, start);
  // Reference precomputed so only the step is timed.
  std::vector<peacock::env::ReferenceSample> refs;
  for (int i = 0; i < 4000; ++i) refs.push_back(trajectory.sample(i * 0.002));
  std::size_t i = 0;
  for (auto _ : state) {
    sim.step(refs[i], 0.0);
    if (++i == refs.size()) i = 0;
    benchmark::DoNotOptimize(sim.state().position.data());
  }
  if (sim.diverged()) state.SkipWithError("diverged");
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Physics + controller steps per second (dynamic mode).
void BM_DynamicStep(benchmark::State& state) {
  runSteps(state, peacock::env::VehicleMode::dynamic);
}
BENCHMARK(BM_DynamicStep);

// Kinematic mode, for comparison (flatness attitude only).
void BM_KinematicStep(benchmark::State& state) {
  runSteps(state, peacock::env::VehicleMode::kinematic);
}
BENCHMARK(BM_KinematicStep);

void BM_TrajectorySample(benchmark::State& state) {
  const Trajectory trajectory = benchTrajectory();
  double t = 0.0;
  for (auto _ : state) {
    const peacock::env::ReferenceSample r = trajectory.sample(t);
    benchmark::DoNotOptimize(r.position.data());
    t += 0.0137;
    if (t > trajectory.duration()) t = 0.0;
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrajectorySample);

}  // namespace
