#include "metrics/stats/complexity_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace peacock::metrics {
namespace {

std::vector<ComplexityPoint> curve(double (*f)(double)) {
  std::vector<ComplexityPoint> points;
  for (const double n : {1e3, 1e4, 1e5, 1e6, 1e7}) points.push_back({n, f(n)});
  return points;
}

TEST(ComplexityFit, AnExactCurveIsItsOwnBestFitWithNoResidual) {
  const CurveFit log_n = bestComplexityFit(curve([](double n) { return 3.0 * std::log2(n); }));
  EXPECT_EQ(log_n.curve, ComplexityCurve::log_n);
  EXPECT_NEAR(log_n.coefficient, 3.0, 1e-12);
  EXPECT_NEAR(log_n.rms, 0.0, 1e-12);
  EXPECT_EQ(bestComplexityFit(curve([](double n) { return 2e-3 * n; })).curve, ComplexityCurve::n);
  EXPECT_EQ(bestComplexityFit(curve([](double) { return 5.0; })).curve, ComplexityCurve::constant);
  EXPECT_EQ(bestComplexityFit(curve([](double n) { return n * std::log2(n); })).curve,
            ComplexityCurve::n_log_n);
  EXPECT_EQ(bestComplexityFit(curve([](double n) { return 1e-9 * n * n; })).curve,
            ComplexityCurve::n_squared);
  EXPECT_EQ(complexityName(ComplexityCurve::log_n), "O(log N)");
}

// Google Benchmark's own fit of a committed run (peacock_microbench
// --benchmark_filter=BM_PeacockScoreVsMapSize --benchmark_format=json): its lgN coefficient and
// RMS are what fitComplexities computes from the same runs.
TEST(ComplexityFit, ReproducesGoogleBenchmarksOwnFitOfARecordedRun) {
  std::ifstream in(std::string(PEACOCK_SOURCE_DIR) +
                   "/tests/metrics/data/google_benchmark_score_vs_map_size.json");
  ASSERT_TRUE(in);
  const nlohmann::json root = nlohmann::json::parse(in);
  std::vector<ComplexityPoint> points;
  double coefficient_ns = 0.0, rms = 0.0;
  for (const nlohmann::json& b : root["benchmarks"]) {
    if (b["run_type"] == "iteration") {
      ASSERT_EQ(b["time_unit"], "us");
      points.push_back({b["map_nodes"].get<double>(), b["cpu_time"].get<double>()});
    } else if (b["name"] == "BM_PeacockScoreVsMapSize_BigO") {
      ASSERT_EQ(b["big_o"], "lgN");
      coefficient_ns = b["cpu_coefficient"].get<double>();
    } else if (b["name"] == "BM_PeacockScoreVsMapSize_RMS") {
      rms = b["rms"].get<double>();
    }
  }
  ASSERT_EQ(points.size(), 5u);
  const std::vector<CurveFit> fits = fitComplexities(points);
  const CurveFit& log_n = fits[static_cast<std::size_t>(ComplexityCurve::log_n)];
  ASSERT_EQ(log_n.curve, ComplexityCurve::log_n);
  EXPECT_NEAR(log_n.coefficient * 1e3, coefficient_ns, 1e-9 * coefficient_ns);  // us -> ns
  EXPECT_NEAR(log_n.rms, rms, 1e-12);
}

TEST(ComplexityFit, TooFewOrInvalidPointsAreRefused) {
  EXPECT_THROW(fitComplexities({{1000.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(fitComplexities({{10.0, 1.0}, {0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(fitComplexities({{10.0, 0.0}, {100.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(fitComplexities({{10.0, 1.0}, {100.0, std::nan("")}}), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::metrics
