#include "metrics/stats/complexity_fit.hpp"

#include <cmath>
#include <stdexcept>

namespace peacock::metrics {

std::string complexityName(ComplexityCurve curve) {
  switch (curve) {
    case ComplexityCurve::constant:
      return "O(1)";
    case ComplexityCurve::log_n:
      return "O(log N)";
    case ComplexityCurve::n:
      return "O(N)";
    case ComplexityCurve::n_log_n:
      return "O(N log N)";
    case ComplexityCurve::n_squared:
      return "O(N^2)";
  }
  return "?";
}

double complexityValue(ComplexityCurve curve, double n) {
  switch (curve) {
    case ComplexityCurve::constant:
      return 1.0;
    case ComplexityCurve::log_n:
      return std::log2(n);
    case ComplexityCurve::n:
      return n;
    case ComplexityCurve::n_log_n:
      return n * std::log2(n);
    case ComplexityCurve::n_squared:
      return n * n;
  }
  return 0.0;
}

std::vector<CurveFit> fitComplexities(const std::vector<ComplexityPoint>& points) {
  std::size_t usable = 0;
  double mean = 0.0;
  for (const ComplexityPoint& p : points) {
    if (!(p.n > 0.0) || !std::isfinite(p.n) || !std::isfinite(p.cost))
      throw std::invalid_argument("complexity fit: every size must be > 0 and every cost finite");
    usable += p.n > 1.0 ? 1 : 0;
    mean += p.cost;
  }
  if (usable < 2) throw std::invalid_argument("complexity fit: expected two sizes above 1");
  mean /= static_cast<double>(points.size());
  if (!(mean > 0.0)) throw std::invalid_argument("complexity fit: expected a positive mean cost");
  std::vector<CurveFit> fits;
  for (const ComplexityCurve curve :
       {ComplexityCurve::constant, ComplexityCurve::log_n, ComplexityCurve::n,
        ComplexityCurve::n_log_n, ComplexityCurve::n_squared}) {
    double tf = 0.0, ff = 0.0;
    for (const ComplexityPoint& p : points) {
      const double f = complexityValue(curve, p.n);
      tf += p.cost * f;
      ff += f * f;
    }
    CurveFit fit;
    fit.curve = curve;
    fit.coefficient = ff > 0.0 ? tf / ff : 0.0;
    double squares = 0.0;
    for (const ComplexityPoint& p : points) {
      const double residual = p.cost - fit.coefficient * complexityValue(curve, p.n);
      squares += residual * residual;
    }
    fit.rms = std::sqrt(squares / static_cast<double>(points.size())) / mean;
    fits.push_back(fit);
  }
  return fits;
}

CurveFit bestComplexityFit(const std::vector<ComplexityPoint>& points) {
  const std::vector<CurveFit> fits = fitComplexities(points);
  CurveFit best = fits.front();
  for (const CurveFit& f : fits)
    if (f.rms < best.rms) best = f;
  return best;
}

}  // namespace peacock::metrics
