#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/trajectory.hpp"
#include "planners/peacock/peacock_params.hpp"

namespace peacock::planners {

/// How the vehicle starts a first step: at cruise speed v along its heading (every cycle after
/// a move) or at rest (the first cycle after take-off and every cycle after a recovery). With
/// limit_rule time_scale there are intermediate start speeds too (PeacockBunch::levels()).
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
/// Start levels: one set of first steps per start speed. Level 0 starts at rest, the top level
/// (levels() - 1) at cruise speed v; with limit_rule time_scale there are speed_levels moving
/// levels, level k at v k / speed_levels, of which those that no time-scaled step ends at are
/// not built (with kill, or with no step above a limit, only rest and v: exactly the bunch
/// before time scaling existed).
///
/// Boundary states (all jerks and accelerations zero at both ends of every step):
///  - first step start: position 0, velocity levelSpeed(level) (1, 0, 0);
///  - nominal first step: lasts T (rest_start_period_factor x T from rest) and ends with
///    velocity v (cos psi_i, sin psi_i, 0): cruise speed along the candidate's horizontal heading,
///    no vertical velocity;
///  - time-scaled first step (limit_rule time_scale, only when the nominal one's sampled peak
///    speed or acceleration exceeds the limits given to the constructor): same end point and
///    heading, end speed levelSpeed(endLevel(...)), and the shortest duration (between the
///    nominal one and time_scale_max times it) at which its sampled peaks are within both
///    limits; the end level minimises that duration plus (v - u)^2 / (2 max_acceleration v), the
///    time regaining v costs. When no level fits, the nominal step is kept (the scorer's checks
///    then block it, as with kill);
///  - second step: starts in its first step's end state (so it depends on the end level), lasts
///    T and ends with velocity v (cos(psi_i + psi_b), sin(psi_i + psi_b), 0). Its z stays constant
///    throughout, since both ends have the same z and zero vertical derivatives. Second steps are
///    only scored, never flown, so their own peaks are not checked.
/// A chosen first step re-anchored at the current pose therefore continues the previous one in
/// position and velocity: the previous step ended at the start speed of the level the next
/// cycle picks, along what is now the heading.
///
/// Search for the duration (deterministic, fixed work): 16 geometric steps from the nominal
/// duration to time_scale_max times it, then 12 bisections between the last step outside the
/// limits and the first within (the peaks are not monotone in the duration: with the end
/// velocity held, a long step overshoots and comes back).
///
/// Sample points: along each step at equal arc-length intervals of L / ceil(L / spacing) <=
/// spacing (L = the step's arc length), excluding the start (the vehicle, or the first step's
/// end, already sampled) and including the end. Stored contiguously per kind so scoring walks
/// memory linearly.
class PeacockBunch {
 public:
  /// Throws std::invalid_argument if validate(params) reports a problem or spacing <= 0.
  /// max_speed and max_acceleration: the limits time_scale stretches first steps to (the
  /// planner passes the scenario's when speed_check / acceleration_check are on; infinite: no
  /// step is stretched).
  PeacockBunch(const PeacockParams& params, double sample_spacing,
               double max_speed = std::numeric_limits<double>::infinity(),
               double max_acceleration = std::numeric_limits<double>::infinity());

  int rows() const { return rows_; }  // yaw count
  int cols() const { return cols_; }  // pitch count
  int branches() const { return branches_; }
  int candidates() const { return rows_ * cols_; }
  int index(int row, int col) const { return row * cols_ + col; }
  /// v and T as flown: the parameters', or with speed_is peak both scaled by speedScale().
  double period() const { return period_; }
  double speed() const { return speed_; }
  /// s of speed_is peak (v = speed / s, T = period * s); 1 with speed_is nominal.
  double speedScale() const { return speed_scale_; }

  int levels() const { return static_cast<int>(first_.size()); }
  double levelSpeed(int level) const { return first_.at(static_cast<std::size_t>(level)).speed; }
  int level(BunchStart start) const { return start == BunchStart::rest ? 0 : levels() - 1; }
  /// Whether the level has first steps: rest and cruise always, a slower one only when some
  /// time-scaled step ends at its speed (so without limits, or with kill, only those two).
  bool levelBuilt(int level) const { return first_.at(static_cast<std::size_t>(level)).built; }
  /// The built level whose start speed is nearest to speed (halfway rounds up): with only rest
  /// and cruise, rest below v / 2 and cruise from v / 2.
  int levelFor(double speed) const;
  double sampleSpacing() const { return spacing_; }

  double yaw(int row) const { return yaw_[static_cast<std::size_t>(row)]; }       // rad
  double pitch(int col) const { return pitch_[static_cast<std::size_t>(col)]; }   // rad
  double branchYaw(int b) const { return branch_[static_cast<std::size_t>(b)]; }  // rad, relative

  const env::PolynomialSegment& firstStep(int level, int candidate) const;
  const env::PolynomialSegment& firstStep(BunchStart start, int candidate) const {
    return firstStep(level(start), candidate);
  }
  /// The level a first step ends at (its end speed is levelSpeed of it): the top level unless
  /// the step was time-scaled.
  int endLevel(int level, int candidate) const {
    return first_.at(static_cast<std::size_t>(level))
        .end_level.at(static_cast<std::size_t>(candidate));
  }
  /// Whether the step is time-scaled (its nominal form exceeded a limit).
  bool timeScaled(int level, int candidate) const {
    return first_.at(static_cast<std::size_t>(level))
               .scaled.at(static_cast<std::size_t>(candidate)) != 0;
  }
  /// The second step from the end of first step (level, candidate).
  const env::PolynomialSegment& secondStep(int level, int candidate, int branch) const;
  /// The second step after the nominal (cruise-speed) end of the first step.
  const env::PolynomialSegment& secondStep(int candidate, int branch) const;
  env::BoundaryState firstStepStart(int level) const;
  env::BoundaryState firstStepStart(BunchStart start) const { return firstStepStart(level(start)); }
  /// The nominal end state (velocity v along the heading).
  env::BoundaryState firstStepEnd(int candidate) const;
  /// The end state of first step (level, candidate): end speed levelSpeed(endLevel(...)).
  env::BoundaryState firstStepEnd(int level, int candidate) const;
  env::BoundaryState secondStepEnd(int candidate, int branch) const;

  std::span<const Eigen::Vector3d> firstStepPoints(int level, int candidate) const;
  std::span<const Eigen::Vector3d> firstStepPoints(BunchStart start, int candidate) const {
    return firstStepPoints(level(start), candidate);
  }
  std::span<const Eigen::Vector3d> secondStepPoints(int level, int candidate, int branch) const;
  std::span<const Eigen::Vector3d> secondStepPoints(int candidate, int branch) const;
  /// Points of the straight stopping path beyond a first step's end: along its end velocity,
  /// at the sample spacing (or less), up to v * recovery_brake_duration / 2 (how far the
  /// recovery brake travels from cruise speed), end included. Shared by both starts.
  std::span<const Eigen::Vector3d> stoppingPoints(int candidate) const;
  // All points of the cruise level's first steps + all second steps after cruise-speed ends.
  std::size_t pointCount() const;

  /// Peak |acceleration| (m/s^2) of a first step, sampled at kAccelerationSamples + 1 evenly
  /// spaced times including both ends. Body-frame yaw does not change it, so it holds for the
  /// re-anchored world-frame step too.
  double peakAcceleration(int level, int candidate) const {
    return first_.at(static_cast<std::size_t>(level))
        .peak_acceleration.at(static_cast<std::size_t>(candidate));
  }
  double peakAcceleration(BunchStart start, int candidate) const {
    return peakAcceleration(level(start), candidate);
  }
  static constexpr int kAccelerationSamples = 64;
  /// Peak speed (m/s) of a first step, sampled at the same times. A minimum-snap step that
  /// turns or climbs overshoots its boundary speeds, so this can exceed v (and max_speed).
  double peakSpeed(int level, int candidate) const {
    return first_.at(static_cast<std::size_t>(level))
        .peak_speed.at(static_cast<std::size_t>(candidate));
  }
  double peakSpeed(BunchStart start, int candidate) const {
    return peakSpeed(level(start), candidate);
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
  void buildFirstSteps(int level, const PeacockParams& params, bool time_scale, double max_speed,
                       double max_acceleration);
  void buildSecondSteps(int end_level);

  struct FirstSteps {  // one start level
    double speed = 0.0;
    std::vector<env::PolynomialSegment> steps;  // per candidate
    Samples points;
    std::vector<double> peak_acceleration, peak_speed;
    std::vector<int> end_level;
    std::vector<unsigned char> scaled;
    bool built = false;
  };
  struct SecondSteps {  // after first steps ending at one level (empty when none does)
    std::vector<env::PolynomialSegment> steps;  // candidate * branches + branch
    Samples points;
  };

  int rows_, cols_, branches_;
  double period_, speed_, spacing_;
  double speed_scale_ = 1.0;
  std::vector<double> yaw_, pitch_, branch_;
  std::vector<FirstSteps> first_;    // by start level
  std::vector<SecondSteps> second_;  // by end level
  Samples stopping_points_;
  double reach_xy_ = 0.0, min_z_ = 0.0, max_z_ = 0.0;
};

}  // namespace peacock::planners
