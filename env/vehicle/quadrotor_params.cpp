#include "env/vehicle/quadrotor_params.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <string>

#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace {

std::string str(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Positive (or non-negative) and finite scalar.
void checkScalar(std::vector<InputError>& out, const std::string& source, const std::string& field,
                 double value, bool allow_zero) {
  const bool ok = std::isfinite(value) && (allow_zero ? value >= 0.0 : value > 0.0);
  if (!ok) {
    out.emplace_back(source, 0, field,
                     std::string("expected a finite number ") + (allow_zero ? ">= 0" : "> 0") +
                         ", got " + str(value));
  }
}

void checkVector(std::vector<InputError>& out, const std::string& source, const std::string& field,
                 const Eigen::Vector3d& value, bool allow_zero) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    checkScalar(out, source, field + "." + kAxis[i], value(i), allow_zero);
}

// Largest root magnitude of a s^2 + b s + c (a > 0, b, c >= 0).
double fastestRoot(double a, double b, double c) {
  const std::complex<double> disc = std::sqrt(std::complex<double>(b * b - 4.0 * a * c, 0.0));
  return std::max(std::abs((-b + disc) / (2.0 * a)), std::abs((-b - disc) / (2.0 * a)));
}

}  // namespace

std::vector<InputError> QuadrotorParams::problems(const std::string& source) const {
  std::vector<InputError> out;
  checkScalar(out, source, "quadrotor.mass", mass, false);
  checkVector(out, source, "quadrotor.inertia", inertia, false);
  checkScalar(out, source, "quadrotor.gravity", gravity, true);
  checkScalar(out, source, "quadrotor.min_thrust", min_thrust, true);
  checkScalar(out, source, "quadrotor.max_thrust", max_thrust, false);
  checkVector(out, source, "quadrotor.max_torque", max_torque, false);
  checkScalar(out, source, "quadrotor.motor_time_constant", motor_time_constant, true);
  checkScalar(out, source, "quadrotor.physics_step", physics_step, false);
  // A step this small makes an episode billions of steps long: it would never finish.
  if (std::isfinite(physics_step) && physics_step > 0.0 && physics_step < limits::kMinPhysicsStep) {
    out.emplace_back(source, 0, "quadrotor.physics_step",
                     "expected a step of at least " + str(limits::kMinPhysicsStep) + " s, got " +
                         str(physics_step));
  }
  if (std::isfinite(min_thrust) && std::isfinite(max_thrust) && min_thrust > max_thrust) {
    out.emplace_back(source, 0, "quadrotor.min_thrust",
                     "expected <= max_thrust (" + str(max_thrust) + "), got " + str(min_thrust));
  }
  // A vehicle that cannot hover cannot fly any plan.
  if (std::isfinite(mass) && std::isfinite(gravity) && std::isfinite(max_thrust) &&
      max_thrust <= mass * gravity) {
    out.emplace_back(source, 0, "quadrotor.max_thrust",
                     "expected more than the weight mass*gravity = " + str(mass * gravity) +
                         " N, got " + str(max_thrust));
  }
  return out;
}

std::vector<InputError> ControllerGains::problems(const std::string& source) const {
  std::vector<InputError> out;
  checkVector(out, source, "controller.kx", kx, true);
  checkVector(out, source, "controller.kv", kv, true);
  checkVector(out, source, "controller.kR", kR, true);
  checkVector(out, source, "controller.kOmega", kOmega, true);
  if (!(max_yaw_error > 0.0) || !(max_yaw_error <= std::numbers::pi)) {
    out.emplace_back(source, 0, "controller.max_yaw_error",
                     "expected a number in (0, pi] (rad), got " + str(max_yaw_error));
  }
  return out;
}

double fastestClosedLoopPole(const QuadrotorParams& params, const ControllerGains& gains) {
  double fastest = 0.0;
  for (int i = 0; i < 3; ++i) {
    fastest = std::max(fastest, fastestRoot(params.mass, gains.kv(i), gains.kx(i)));
    fastest = std::max(fastest, fastestRoot(params.inertia(i), gains.kOmega(i), gains.kR(i)));
  }
  if (params.motor_time_constant > 0.0) {
    fastest = std::max(fastest, 1.0 / params.motor_time_constant);
  }
  return fastest;
}

std::string fastestPoleField(const QuadrotorParams& params, const ControllerGains& gains) {
  double fastest = -1.0;
  std::string field;
  const auto consider = [&](double a, double b, double c, const char* stiffness,
                            const char* damping) {
    const double pole = fastestRoot(a, b, c);
    if (pole > fastest) {
      fastest = pole;
      field = b * b > 4.0 * a * c ? damping : stiffness;  // overdamped: the damping root leads
    }
  };
  for (int i = 0; i < 3; ++i) {
    consider(params.mass, gains.kv(i), gains.kx(i), "controller.kx", "controller.kv");
    consider(params.inertia(i), gains.kOmega(i), gains.kR(i), "controller.kR", "controller.kOmega");
  }
  if (params.motor_time_constant > 0.0 && 1.0 / params.motor_time_constant > fastest)
    field = "quadrotor.motor_time_constant";
  return field;
}

std::vector<InputError> problems(const QuadrotorParams& params, const ControllerGains& gains,
                                 const std::string& source) {
  std::vector<InputError> out = params.problems(source);
  std::vector<InputError> gain_problems = gains.problems(source);
  out.insert(out.end(), gain_problems.begin(), gain_problems.end());
  if (!out.empty()) return out;  // the pole estimate needs valid numbers

  // Linearised loops: position m s^2 + kv s + kx, attitude J s^2 + kOmega s + kR, motor lag.
  const double lambda = fastestClosedLoopPole(params, gains);
  const double product = lambda * params.physics_step;
  if (!(product < kRk4StabilityLimit)) {
    out.emplace_back(source, 0, "quadrotor.physics_step",
                     "step " + str(params.physics_step) +
                         " s is too large for RK4 stability with these gains: fastest "
                         "closed-loop pole |lambda| = " +
                         str(lambda) + " 1/s gives |lambda*dt| = " + str(product) +
                         " >= " + str(kRk4StabilityLimit) + "; use a step below " +
                         str(kRk4StabilityLimit / lambda) + " s or softer gains");
  }
  return out;
}

void validate(const QuadrotorParams& params, const ControllerGains& gains,
              const std::string& source) {
  const std::vector<InputError> found = problems(params, gains, source);
  if (!found.empty()) throw found.front();
}

}  // namespace peacock::env
