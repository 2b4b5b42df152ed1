#pragma once

#include <string>
#include <vector>

namespace peacock::metrics {

/// Which curve best explains a cost measured at several problem sizes, fitted as Google
/// Benchmark's Complexity() does (benchmark/src/complexity.cc): for each curve f, the
/// least-squares coefficient c = sum(t f) / sum(f^2) through the origin, and the RMS of the
/// residuals divided by the mean cost. The curve with the smallest RMS is the best fit.

enum class ComplexityCurve { constant, log_n, n, n_log_n, n_squared };

/// "O(1)", "O(log N)", "O(N)", "O(N log N)", "O(N^2)".
std::string complexityName(ComplexityCurve curve);
/// The curve's value at n (log base 2, as Google Benchmark's lgN).
double complexityValue(ComplexityCurve curve, double n);

struct ComplexityPoint {
  double n = 0.0;     // problem size (> 0)
  double cost = 0.0;  // measured cost at that size
};

struct CurveFit {
  ComplexityCurve curve = ComplexityCurve::constant;
  double coefficient = 0.0;
  double rms = 0.0;  // relative: RMS of the residuals / mean cost
};

/// Every curve's fit, in the enum's order. Needs at least two points with n > 1 and costs
/// whose mean is positive (std::invalid_argument otherwise).
std::vector<CurveFit> fitComplexities(const std::vector<ComplexityPoint>& points);

/// The fit with the smallest RMS (ties to the slower-growing curve).
CurveFit bestComplexityFit(const std::vector<ComplexityPoint>& points);

}  // namespace peacock::metrics
