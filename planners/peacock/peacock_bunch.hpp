#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "env/trajectory.hpp"
#include "planners/min_snap.hpp"
#include "planners/peacock/peacock_params.hpp"

namespace peacock::planners {

/// How the vehicle starts a first step: at cruise speed v along its heading (every cycle after
/// a move) or at rest (the first cycle after take-off and every cycle after a recovery).
enum class BunchStart { cruise, rest };

/// The peacock trajectory (paper Section 3.1, Eq. 4-5, Fig. 2), precomputed once in the body
/// frame: origin at the vehicle, x along its heading, z up.
///
/// Candidates: yaw_count x pitch_count first steps, indexed (row, col) = (yaw index i, pitch
/// index j) as in Eq. 4 (psi_i, theta_j); candidate index = row * pitch_count + col. First-step
/// end (Eq. 4, with vT in z too): vT (cos psi cos theta, sin psi cos theta, sin theta).
/// Each first step has branch_count second steps (Eq. 5, with vT): the branch yaw psi_b is
/// RELATIVE to the candidate's heading psi_i (the peacock tail of Fig. 2 fans out around each
/// first step), altitude held: end = first end + vT (cos(psi_i + psi_b), sin(psi_i + psi_b), 0).
/// Angles are evenly spaced over [min, max] (the midpoint when count = 1).
///
/// Boundary states (all jerks and accelerations zero at both ends of every step):
///  - first step start: position 0, velocity v (1, 0, 0) for BunchStart::cruise, 0 for rest;
///  - first step end: velocity v (cos psi_i, sin psi_i, 0): cruise speed along the candidate's
///    horizontal heading, no vertical velocity;
///  - second step: starts in the first step's end state, ends with velocity
///    v (cos(psi_i + psi_b), sin(psi_i + psi_b), 0). Its z stays constant throughout, since both
///    ends have the same z and zero vertical derivatives.
/// A chosen first step re-anchored at the current pose therefore continues the previous one in
/// position and velocity: the previous step ended at cruise speed along what is now the heading.
/// Second steps do not depend on the start, so both starts share them.
///
/// Sample points: along each step at equal arc-length intervals of L / ceil(L / spacing) <=
/// spacing (L = the step's arc length), excluding the start (the vehicle, or the first step's
/// end, already sampled) and including the end. Stored contiguously per kind so scoring walks
/// memory linearly.
class PeacockBunch {
 public:
  /// Throws std::invalid_argument if validate(params) reports a problem or spacing <= 0.
  PeacockBunch(const PeacockParams& params, double sample_spacing);

  int rows() const { return rows_; }  // yaw count
  int cols() const { return cols_; }  // pitch count
  int branches() const { return branches_; }
  int candidates() const { return rows_ * cols_; }
  int index(int row, int col) const { return row * cols_ + col; }
  double period() const { return period_; }
  double speed() const { return speed_; }
  double sampleSpacing() const { return spacing_; }

  double yaw(int row) const { return yaw_[static_cast<std::size_t>(row)]; }       // rad
  double pitch(int col) const { return pitch_[static_cast<std::size_t>(col)]; }   // rad
  double branchYaw(int b) const { return branch_[static_cast<std::size_t>(b)]; }  // rad, relative

  const env::PolynomialSegment& firstStep(BunchStart start, int candidate) const;
  const env::PolynomialSegment& secondStep(int candidate, int branch) const;
  BoundaryState firstStepStart(BunchStart start) const;
  BoundaryState firstStepEnd(int candidate) const;
  BoundaryState secondStepEnd(int candidate, int branch) const;

  std::span<const Eigen::Vector3d> firstStepPoints(BunchStart start, int candidate) const;
  std::span<const Eigen::Vector3d> secondStepPoints(int candidate, int branch) const;
  /// Points of the straight stopping path beyond a first step's end: along its end velocity,
  /// at the sample spacing (or less), up to v * recovery_brake_duration / 2 (how far the
  /// recovery brake travels from cruise speed), end included. Shared by both starts.
  std::span<const Eigen::Vector3d> stoppingPoints(int candidate) const;
  std::size_t pointCount() const;  // all points of one start's first steps + all second steps

  /// Peak |acceleration| (m/s^2) of a first step, sampled at kAccelerationSamples + 1 evenly
  /// spaced times including both ends. Body-frame yaw does not change it, so it holds for the
  /// re-anchored world-frame step too.
  double peakAcceleration(BunchStart start, int candidate) const {
    return peak_acceleration_[static_cast<int>(start)][static_cast<std::size_t>(candidate)];
  }
  static constexpr int kAccelerationSamples = 64;
  /// Peak speed (m/s) of a first step, sampled at the same times. A minimum-snap step that
  /// turns or climbs overshoots its boundary speeds, so this can exceed v (and max_speed).
  double peakSpeed(BunchStart start, int candidate) const {
    return peak_speed_[static_cast<int>(start)][static_cast<std::size_t>(candidate)];
  }

  /// Bounds of every sample point and trajectory: max horizontal distance from the origin and
  /// the z range (for sizing a local lookup cache).
  double horizontalReach() const { return reach_xy_; }
  double minZ() const { return min_z_; }
  double maxZ() const { return max_z_; }

 private:
  struct Samples {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::size_t> offsets;  // trajectory k owns points[offsets[k], offsets[k+1])
    std::span<const Eigen::Vector3d> of(std::size_t k) const {
      return {points.data() + offsets[k], offsets[k + 1] - offsets[k]};
    }
  };
  // Appends segment's sample points to out; its time-grid positions go to grid_out when given
  // (a base shape, transformed later), else into the reach bounds.
  void sample(const env::PolynomialSegment& segment, Samples& out,
              std::vector<Eigen::Vector3d>* grid_out = nullptr);
  void noteExtent(const Eigen::Vector3d& p);

  int rows_, cols_, branches_;
  double period_, speed_, spacing_;
  std::vector<double> yaw_, pitch_, branch_;
  std::vector<env::PolynomialSegment> first_[2];  // by BunchStart
  std::vector<env::PolynomialSegment> second_;    // candidate * branches + branch
  Samples first_points_[2];
  Samples second_points_;
  Samples stopping_points_;
  std::vector<double> peak_acceleration_[2];  // by BunchStart, per candidate
  std::vector<double> peak_speed_[2];         // by BunchStart, per candidate
  double reach_xy_ = 0.0, min_z_ = 0.0, max_z_ = 0.0;
};

}  // namespace peacock::planners
