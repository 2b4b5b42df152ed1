#include "env/vehicle/se3_controller.hpp"

#include <cmath>

#include "env/trajectory/yaw_policy.hpp"

namespace peacock::env {
namespace {

constexpr double kTinyForce = 1e-9;  // N (or m/s^2): below this b3 is undefined
constexpr double kTinyCross = 1e-6;  // |b3 x b1c| below this: b3 ~ along the heading

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

// A unit vector u = v/|v| and its first two time derivatives.
struct Normalized {
  Eigen::Vector3d value;
  Eigen::Vector3d rate;
  Eigen::Vector3d acceleration;
};

// n = |v|, n' = u.v', u' = (v' - n' u)/n, u'' = (v'' - n'' u - 2 n' u')/n, n'' = u'.v' + u.v''.
Normalized normalized(const Eigen::Vector3d& v, const Eigen::Vector3d& v_dot,
                      const Eigen::Vector3d& v_ddot) {
  Normalized out;
  const double n = v.norm();
  out.value = v / n;
  const double n_dot = out.value.dot(v_dot);
  out.rate = (v_dot - n_dot * out.value) / n;
  const double n_ddot = out.rate.dot(v_dot) + out.value.dot(v_ddot);
  out.acceleration = (v_ddot - n_ddot * out.value - 2.0 * n_dot * out.rate) / n;
  return out;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return Eigen::Vector3d(m(2, 1), m(0, 2), m(1, 0)); }

}  // namespace

DesiredAttitude desiredAttitude(const Eigen::Vector3d& force, const Eigen::Vector3d& force_rate,
                                const Eigen::Vector3d& force_acceleration, double yaw,
                                double yaw_rate, const Eigen::Matrix3d& fallback) {
  DesiredAttitude out;
  // b3 = F/|F|. Free fall (or NaN): no thrust direction to align with; keep the fallback's.
  Normalized b3{fallback.col(2), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (force.norm() > kTinyForce) b3 = normalized(force, force_rate, force_acceleration);

  // b2 = c/|c| with c = b3 x b1c; b1c turns at yaw_rate (yaw acceleration taken as zero).
  const double cy = std::cos(yaw);
  const double sy = std::sin(yaw);
  const Eigen::Vector3d b1c(cy, sy, 0.0);
  const Eigen::Vector3d b1c_dot = yaw_rate * Eigen::Vector3d(-sy, cy, 0.0);
  const Eigen::Vector3d b1c_ddot = -yaw_rate * yaw_rate * b1c;
  const Eigen::Vector3d c = b3.value.cross(b1c);
  Normalized b2{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (c.norm() >= kTinyCross) {
    const Eigen::Vector3d c_dot = b3.rate.cross(b1c) + b3.value.cross(b1c_dot);
    const Eigen::Vector3d c_ddot =
        b3.acceleration.cross(b1c) + 2.0 * b3.rate.cross(b1c_dot) + b3.value.cross(b1c_ddot);
    b2 = normalized(c, c_dot, c_ddot);
  } else {
    // b3 ~ along the heading: take the fallback's b2, made orthogonal to b3; rates unknown.
    const Eigen::Vector3d y = fallback.col(1) - fallback.col(1).dot(b3.value) * b3.value;
    b2.value = y.normalized();
  }
  const Eigen::Vector3d b1 = b2.value.cross(b3.value);
  const Eigen::Vector3d b1_dot = b2.rate.cross(b3.value) + b2.value.cross(b3.rate);
  out.rotation.col(0) = b1;
  out.rotation.col(1) = b2.value;
  out.rotation.col(2) = b3.value;

  // R' = R hat(Omega): R^T b3' = Omega x e3 = (w_y, -w_x, 0) and w_z = b2 . b1' = -b1 . b2'.
  const Eigen::Vector3d b3_dot_body = out.rotation.transpose() * b3.rate;
  out.body_rates = Eigen::Vector3d(-b3_dot_body.y(), b3_dot_body.x(), -b1.dot(b2.rate));
  // Differentiating: R^T b3'' - Omega x (R^T b3') = Omega' x e3, w_z' = -(b1'.b2' + b1.b2'').
  const Eigen::Vector3d rhs =
      out.rotation.transpose() * b3.acceleration - out.body_rates.cross(b3_dot_body);
  out.body_acceleration =
      Eigen::Vector3d(-rhs.y(), rhs.x(), -(b1_dot.dot(b2.rate) + b1.dot(b2.acceleration)));
  return out;
}

Se3Controller::Se3Controller(const QuadrotorParams& params, const ControllerGains& gains)
    : params_(params), gains_(gains) {
  validate(params_, gains_);
}

ControlInput Se3Controller::compute(const RigidBodyState& state, const ReferenceSample& ref,
                                    double yaw, double yaw_rate) {
  const double m = params_.mass;
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d& R = state.rotation;
  const Eigen::Vector3d& w = state.body_rates;

  // Translational loop: desired force (the paper's b_z,d numerator).
  position_error_ = ref.position - state.position;
  const Eigen::Vector3d velocity_error = ref.velocity - state.velocity;
  const Eigen::Vector3d force = gains_.kx.cwiseProduct(position_error_) +
                                gains_.kv.cwiseProduct(velocity_error) + m * params_.gravity * e3 +
                                m * ref.acceleration;
  // Tilt before yaw: the attitude loop never sees more than max_yaw_error of yaw error.
  const double heading = headingOf(R);
  const double yaw_error = wrapAngle(yaw - heading);
  const double bounded_yaw = std::abs(yaw_error) <= gains_.max_yaw_error
                                 ? yaw
                                 : heading + std::copysign(gains_.max_yaw_error, yaw_error);
  desired_ = desiredAttitude(force, m * ref.jerk, m * ref.snap, bounded_yaw, yaw_rate, R);

  // Rotational loop.
  const Eigen::Matrix3d& Rd = desired_.rotation;
  const Eigen::Matrix3d RtRd = R.transpose() * Rd;
  rotation_error_ = 0.5 * vee(Rd.transpose() * R - R.transpose() * Rd);
  const Eigen::Vector3d wd_body = RtRd * desired_.body_rates;  // Omega_d in the body frame
  const Eigen::Vector3d rate_error = w - wd_body;
  const Eigen::Vector3d& J = params_.inertia;

  ControlInput out;
  out.thrust = force.dot(R.col(2));
  out.torque = -gains_.kR.cwiseProduct(rotation_error_) - gains_.kOmega.cwiseProduct(rate_error) +
               w.cross(J.cwiseProduct(w)) -
               J.cwiseProduct(hat(w) * wd_body - RtRd * desired_.body_acceleration);
  return out;
}

}  // namespace peacock::env
