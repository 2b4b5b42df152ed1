#include "planners/peacock/peacock_scorer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "env/map/occupancy_map.hpp"
#include "planners/peacock/peacock_bunch.hpp"

namespace peacock::planners {
namespace {

// The paper's literal reading; tests that need an addition switch it on.
PeacockParams literalParams() { return literalAlgorithm1Params(); }

// --- Hand-built maps through ScanFrames -------------------------------------------------------
// With max_range 0.3 m (< one 0.5 m leaf from its centre to beyond the next face), a frame whose
// origin is a leaf centre and whose only ray has no hit clears exactly that leaf; a frame whose
// origin and hit are the same point marks exactly that leaf occupied.

env::MapParams handMapParams() {
  env::MapParams p;
  p.max_range = 0.3;
  return p;
}

Eigen::Vector3d leafCentre(const Eigen::Vector3d& p, double res = 0.5) {
  return ((p / res).array().floor() + 0.5) * res;
}

void markFree(env::OccupancyMap& map, const Eigen::Vector3d& p) {
  env::ScanFrame f;
  f.origin = leafCentre(p);
  f.free_ray_ends = {f.origin + Eigen::Vector3d(100.0, 0.0, 0.0)};
  map.insert(f);
}

void markOccupied(env::OccupancyMap& map, const Eigen::Vector3d& p) {
  env::ScanFrame f;
  f.origin = leafCentre(p);
  f.hits = {f.origin};
  for (int i = 0; i < 3; ++i) map.insert(f);  // enough hits to win over earlier misses
}

// Every cell at the given stride in [lo, hi] free.
void markFreeBox(env::OccupancyMap& map, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 double stride) {
  for (double x = lo.x(); x <= hi.x(); x += stride)
    for (double y = lo.y(); y <= hi.y(); y += stride)
      for (double z = lo.z(); z <= hi.z(); z += stride) markFree(map, {x, y, z});
}

// --- An independent, literal Algorithm 1 (no cache, no early exit) -----------------------------

struct Oracle {
  PeacockParams params = literalParams();
  double vehicle_radius = 0.35;
  std::vector<env::Aabb> flight;
  double max_acceleration = std::numeric_limits<double>::infinity();

  enum Cls { kFree, kUnknown, kBlocked };

  Cls classify(const env::OccupancyMap& map, const Eigen::Vector3d& p, bool first) const {
    if (params.flight_volume_check && !flight.empty()) {
      bool inside = false;
      for (const env::Aabb& b : flight) inside = inside || b.contains(p);
      if (!inside) return kBlocked;
    }
    const env::CellState s = map.state(p, params.search_depth);
    if (s == env::CellState::occupied) return kBlocked;
    if (s == env::CellState::unknown && first && params.unknown_first_step_blocks) return kBlocked;
    if (params.safety_check) {
      const double r = vehicle_radius + params.safety_margin;
      const double c = 0.5 * std::pow(2.0, 16 - static_cast<int>(params.safety_search_depth));
      const Eigen::Vector3d base = (p / c).array().floor();
      for (int dx = -2; dx <= 2; ++dx)
        for (int dy = -2; dy <= 2; ++dy)
          for (int dz = -2; dz <= 2; ++dz) {
            const Eigen::Vector3d lo = (base + Eigen::Vector3d(dx, dy, dz)) * c;
            const Eigen::Vector3d nearest = p.cwiseMax(lo).cwiseMin((lo.array() + c).matrix());
            if ((nearest - p).norm() > r) continue;
            const Eigen::Vector3d centre = (lo.array() + 0.5 * c).matrix();
            const env::CellState near = map.state(centre, params.safety_search_depth);
            if (near == env::CellState::occupied) return kBlocked;
            if (near == env::CellState::unknown && first && params.unknown_in_safety_ball_blocks)
              return kBlocked;
          }
    }
    return s == env::CellState::free ? kFree : kUnknown;
  }

  Eigen::MatrixXd score(const PeacockBunch& bunch, BunchStart start, const env::OccupancyMap& map,
                        const Eigen::Vector3d& position, double yaw) const {
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::MatrixXd m(bunch.rows(), bunch.cols());
    for (int c = 0; c < bunch.candidates(); ++c) {
      bool zero = params.acceleration_check && bunch.peakAcceleration(start, c) > max_acceleration;
      double total = 0.0;
      for (const Eigen::Vector3d& p : bunch.firstStepPoints(start, c)) {
        const Cls k = classify(map, position + rz * p, true);
        if (k == kBlocked) zero = true;
        total += k == kFree ? params.score_free : (k == kUnknown ? params.score_unknown : 0.0);
      }
      if (params.stopping_path_check) {
        for (const Eigen::Vector3d& p : bunch.stoppingPoints(c))
          if (classify(map, position + rz * p, true) == kBlocked) zero = true;
      }
      for (int b = 0; b < bunch.branches(); ++b) {
        bool branch_zero = false;
        double sum = 0.0;
        for (const Eigen::Vector3d& p : bunch.secondStepPoints(c, b)) {
          const Cls k = classify(map, position + rz * p, false);
          if (k == kBlocked) branch_zero = true;
          sum += k == kFree ? params.score_free : (k == kUnknown ? params.score_unknown : 0.0);
        }
        if (branch_zero && params.second_step_occupied == SecondStepOccupied::whole_candidate)
          zero = true;
        if (!branch_zero) total += sum;
      }
      m(c / bunch.cols(), c % bunch.cols()) = zero ? 0.0 : total;
    }
    return m;
  }
};

// Number of sample points of a candidate, first step plus all branches.
double pointsOf(const PeacockBunch& bunch, BunchStart start, int c) {
  double n = static_cast<double>(bunch.firstStepPoints(start, c).size());
  for (int b = 0; b < bunch.branches(); ++b)
    n += static_cast<double>(bunch.secondStepPoints(c, b).size());
  return n;
}

class PeacockScorerTest : public ::testing::Test {
 protected:
  PeacockParams params = literalParams();
  PeacockBunch bunch{params, 0.5};
  env::OccupancyMap map{handMapParams()};
  // Leaf centres, so straight-line paths run through cell middles, not faces.
  Eigen::Vector3d position{0.25, 0.25, 2.25};

  ScoreResult run(const PeacockParams& p, double radius = 0.35, std::vector<env::Aabb> flight = {},
                  double yaw = 0.0, BunchStart start = BunchStart::cruise,
                  double max_acceleration = std::numeric_limits<double>::infinity()) {
    PeacockScorer scorer(p, radius, flight, max_acceleration);
    ScoreResult r = scorer.score(bunch, start, map, position, yaw);
    Oracle oracle{p, radius, flight, max_acceleration};
    const Eigen::MatrixXd expected = oracle.score(bunch, start, map, position, yaw);
    EXPECT_TRUE((r.matrix.array() == expected.array()).all()) << "scorer\n"
                                                              << r.matrix << "\noracle\n"
                                                              << expected;
    return r;
  }
};

// --- selectBest: the tie rule ----------------------------------------------------------------

TEST(SelectBest, UniqueMaximum) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(9, 9, 3.0);
  m(1, 7) = 5.0;
  const BestCell b = selectBest(m);
  EXPECT_EQ(b.row, 1);
  EXPECT_EQ(b.col, 7);
  EXPECT_EQ(b.score, 5.0);
  EXPECT_EQ(b.tied, 1);
}

TEST(SelectBest, OddTieTakesTheMedianRowAndColumn) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
  m(2, 6) = m(2, 2) = m(6, 2) = 4.0;  // rows {2,2,6} -> 2, cols {2,2,6} -> 2
  const BestCell b = selectBest(m);
  EXPECT_EQ(b.row, 2);
  EXPECT_EQ(b.col, 2);
  EXPECT_EQ(b.tied, 3);
}

TEST(SelectBest, TwoTiedCellsAlreadyUseTheMedianRule) {
  // "size(Max_score) > 2" read as "more than one": (3,4) and (4,4) -> median row 3.5 -> toward
  // the centre 4; the literal reading would return the first found, (3,4).
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
  m(3, 4) = m(4, 4) = 1.0;
  BestCell b = selectBest(m);
  EXPECT_EQ(b.row, 4);
  EXPECT_EQ(b.col, 4);
  // Mirror image: (4,4), (5,4) -> 4.5 -> 4.
  m.setZero();
  m(4, 4) = m(5, 4) = 1.0;
  b = selectBest(m);
  EXPECT_EQ(b.row, 4);
  // Off centre: (6,1), (7,1) -> 6.5 -> 6 (toward 4).
  m.setZero();
  m(6, 1) = m(7, 1) = 1.0;
  b = selectBest(m);
  EXPECT_EQ(b.row, 6);
  EXPECT_EQ(b.col, 1);
}

TEST(SelectBest, MedianCellNotTiedFallsBackToTheNearestTiedCell) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
  m(2, 6) = m(6, 2) = m(7, 7) = 2.0;  // median (6, 6) scores 0
  BestCell b = selectBest(m);
  EXPECT_EQ(b.row, 7);
  EXPECT_EQ(b.col, 7);
  // Median (3, 4) between (2,4) and (4,4) at equal distance: the one nearer the centre wins.
  m.setZero();
  m(2, 4) = m(4, 4) = 2.0;
  b = selectBest(m);
  EXPECT_EQ(b.row, 4);
  EXPECT_EQ(b.col, 4);
}

TEST(SelectBest, AllZeroPicksTheCentre) {
  const BestCell b = selectBest(Eigen::MatrixXd::Zero(9, 9));
  EXPECT_EQ(b.row, 4);
  EXPECT_EQ(b.col, 4);
  EXPECT_EQ(b.score, 0.0);
  EXPECT_EQ(b.tied, 81);
}

TEST(SelectBest, RowOfTiesIsMirrorSymmetric) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
  for (int c = 0; c < 9; ++c) m(0, c) = 1.0;  // whole first row tied
  BestCell b = selectBest(m);
  EXPECT_EQ(b.row, 0);
  EXPECT_EQ(b.col, 4);
  m.setZero();
  m(0, 1) = m(0, 2) = m(0, 5) = m(0, 6) = 1.0;  // cols {1,2,5,6}: (2+5)/2 = 3.5 -> 4 -> not tied
  b = selectBest(m);
  EXPECT_EQ(b.row, 0);
  EXPECT_EQ(b.col, 5);  // nearest tied cell to (0, 4)
  m.setZero();
  m(0, 7) = m(0, 6) = m(0, 3) = m(0, 2) = 1.0;  // the mirror image: (3+6)/2 = 4.5 -> 4
  b = selectBest(m);
  EXPECT_EQ(b.row, 0);
  EXPECT_EQ(b.col, 3);  // the mirror of 5
}

// --- Scoring ---------------------------------------------------------------------------------

TEST_F(PeacockScorerTest, AllUnknownMapScoresBTimesThePointCount) {
  const ScoreResult r = run(params);
  for (int c = 0; c < 81; ++c) {
    EXPECT_EQ(r.matrix(c / 9, c % 9), 2.0 * pointsOf(bunch, BunchStart::cruise, c));
  }
  EXPECT_EQ(r.candidates, 81u);
  EXPECT_EQ(r.max_score, r.matrix.maxCoeff());
  const BestCell best = selectBest(r.matrix);
  EXPECT_EQ(r.best_row, best.row);
  EXPECT_EQ(r.best_col, best.col);
  EXPECT_GT(r.lookups, 0u);
  EXPECT_LT(r.lookups, r.cell_queries);  // the cache answers repeated cells
  EXPECT_GE(r.cell_queries, r.points);
}

TEST_F(PeacockScorerTest, CacheKeepsOneLookupPerCellAndNoSafetyMeansOneQueryPerPoint) {
  PeacockParams p = params;
  p.safety_check = false;
  const ScoreResult r = run(p);
  EXPECT_EQ(r.cell_queries, r.points);
  EXPECT_EQ(r.points, static_cast<std::uint64_t>(bunch.pointCount()));
  EXPECT_LT(r.lookups, r.points / 3);
}

TEST_F(PeacockScorerTest, FreeSpaceScoresA) {
  markFreeBox(map, position + Eigen::Vector3d(-2, -12, -5), position + Eigen::Vector3d(12, 12, 5),
              1.0);
  const ScoreResult r = run(params);
  for (int c = 0; c < 81; ++c) {
    EXPECT_EQ(r.matrix(c / 9, c % 9), 1.0 * pointsOf(bunch, BunchStart::cruise, c)) << c;
  }
  // Only the centre grid cell's point count is compared by the tie rule; at least one cell wins.
  EXPECT_GT(r.max_score, 0.0);
}

TEST_F(PeacockScorerTest, OccupiedFirstStepPointZeroesItsCandidate) {
  PeacockParams p = params;
  p.search_depth = 16;
  p.safety_check = false;
  markOccupied(map, position + Eigen::Vector3d(3.0, 0.0, 0.0));
  const ScoreResult r = run(p);
  EXPECT_EQ(r.matrix(4, 4), 0.0);
  EXPECT_GT(r.matrix(4, 3), 0.0);
  EXPECT_GT(r.matrix(0, 0), 0.0);
  EXPECT_NE(r.best_row * 9 + r.best_col, 4 * 9 + 4);
}

TEST_F(PeacockScorerTest, SecondStepModes) {
  PeacockParams p = params;
  p.search_depth = 16;
  p.safety_check = false;
  // On the straight branch (3) of the straight candidate (4,4), 2.5 m past the first step.
  markOccupied(map, position + Eigen::Vector3d(7.5, 0.0, 0.0));
  const double unknown_total = 2.0 * pointsOf(bunch, BunchStart::cruise, bunch.index(4, 4));
  const double straight_branch =
      2.0 * static_cast<double>(bunch.secondStepPoints(bunch.index(4, 4), 3).size());

  p.second_step_occupied = SecondStepOccupied::whole_candidate;
  const ScoreResult whole = run(p);
  EXPECT_EQ(whole.matrix(4, 4), 0.0);

  p.second_step_occupied = SecondStepOccupied::branch_only;
  const ScoreResult branch = run(p);
  EXPECT_GT(branch.matrix(4, 4), 0.0);
  EXPECT_LE(branch.matrix(4, 4), unknown_total - straight_branch);
  // Every candidate zeroed by branch_only is zeroed by whole_candidate too, never the reverse.
  EXPECT_TRUE(((branch.matrix.array() == 0.0) <= (whole.matrix.array() == 0.0)).all());
  EXPECT_TRUE((branch.matrix.array() >= whole.matrix.array()).all());
}

TEST_F(PeacockScorerTest, SafetyBallBlocksNearMisses) {
  PeacockParams p = params;
  p.search_depth = 16;
  // Cell y in [0.5, 1.0] beside the straight path (y = 0.25): 0.25 m from it.
  markOccupied(map, position + Eigen::Vector3d(3.0, 0.5, 0.0));
  const double unknown_total = 2.0 * pointsOf(bunch, BunchStart::cruise, bunch.index(4, 4));

  p.safety_check = false;
  EXPECT_EQ(run(p, 0.2).matrix(4, 4), unknown_total);
  p.safety_check = true;
  p.safety_margin = 0.0;
  EXPECT_EQ(run(p, 0.2).matrix(4, 4), unknown_total);  // ball 0.2 m < 0.25 m
  p.safety_margin = 0.1;
  EXPECT_EQ(run(p, 0.2).matrix(4, 4), 0.0);  // ball 0.3 m > 0.25 m
}

TEST_F(PeacockScorerTest, FlightVolumeBlocksLikeOccupied) {
  env::Aabb box;
  box.min = position + Eigen::Vector3d(-50, -50, -10);
  box.max = position + Eigen::Vector3d(50, 50, 1.0);  // climbs of 20 deg and more end 1.7 m up
  const ScoreResult r = run(params, 0.35, {box});
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) {
      const double expected =
          col >= 6 ? 0.0 : 2.0 * pointsOf(bunch, BunchStart::cruise, bunch.index(row, col));
      EXPECT_EQ(r.matrix(row, col), expected) << row << "," << col;
    }
  }
  PeacockParams off = params;
  off.flight_volume_check = false;
  EXPECT_GT(run(off, 0.35, {box}).matrix(0, 8), 0.0);
}

TEST_F(PeacockScorerTest, UnknownFirstStepBlocksOption) {
  PeacockParams p = params;
  p.unknown_first_step_blocks = true;
  const ScoreResult unknown = run(p);
  EXPECT_EQ(unknown.max_score, 0.0);
  // Free first steps pass; unknown second steps still add b.
  markFreeBox(map, position + Eigen::Vector3d(-2, -6, -5), position + Eigen::Vector3d(6, 6, 5),
              1.0);
  const ScoreResult known = run(p);
  EXPECT_GT(known.max_score, 0.0);
}

TEST_F(PeacockScorerTest, AccelerationCheckBlocksCandidatesAboveTheLimit) {
  PeacockParams p = params;
  p.acceleration_check = true;
  // Cruise: straight ahead needs no acceleration; 15 deg level about 6.6 m/s^2; 60 deg turns
  // and 40 deg climbs over 20 (docs/paper_fidelity.md).
  const int straight = bunch.index(4, 4);
  EXPECT_LT(bunch.peakAcceleration(BunchStart::cruise, straight), 1e-6);
  EXPECT_GT(bunch.peakAcceleration(BunchStart::cruise, bunch.index(0, 4)), 20.0);
  EXPECT_GT(bunch.peakAcceleration(BunchStart::cruise, bunch.index(4, 8)), 20.0);
  const ScoreResult r = run(p, 0.35, {}, 0.0, BunchStart::cruise, 10.0);
  int allowed = 0;
  for (int c = 0; c < bunch.candidates(); ++c) {
    const bool feasible = bunch.peakAcceleration(BunchStart::cruise, c) <= 10.0;
    EXPECT_EQ(r.matrix(c / 9, c % 9) > 0.0, feasible) << c;
    allowed += feasible ? 1 : 0;
  }
  EXPECT_EQ(r.infeasible, static_cast<std::uint64_t>(81 - allowed));
  EXPECT_GT(allowed, 1);
  // The rest bunch's longer first step keeps every candidate under 10 m/s^2.
  EXPECT_EQ(run(p, 0.35, {}, 0.0, BunchStart::rest, 10.0).infeasible, 0u);
  // Off: the limit is ignored.
  p.acceleration_check = false;
  EXPECT_EQ(run(p, 0.35, {}, 0.0, BunchStart::cruise, 10.0).infeasible, 0u);
}

// Peak speed of a first step, sampled far more densely than the bunch's own 65 samples.
double densePeakSpeed(const env::PolynomialSegment& step) {
  const env::Trajectory t({step});
  double peak = 0.0;
  for (int k = 0; k <= 2000; ++k)
    peak = std::max(peak, t.sample(step.duration * k / 2000).velocity.norm());
  return peak;
}

TEST_F(PeacockScorerTest, SpeedCheckKeepsEveryScoringCandidateWithinMaxSpeed) {
  PeacockParams p = params;
  p.acceleration_check = true;
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    // Without the speed check, candidates within 10 m/s^2 still overshoot 5 m/s.
    PeacockScorer unchecked(p, 0.35, {}, 10.0, 5.0);
    const ScoreResult loose = unchecked.score(bunch, start, map, position, 0.0);
    double worst = 0.0;
    for (int c = 0; c < bunch.candidates(); ++c) {
      if (loose.matrix(c / 9, c % 9) > 0.0)
        worst = std::max(worst, densePeakSpeed(bunch.firstStep(start, c)));
    }
    if (start == BunchStart::cruise) {
      EXPECT_GT(worst, 5.2);
    }

    PeacockParams checked_params = p;
    checked_params.speed_check = true;
    PeacockScorer checked(checked_params, 0.35, {}, 10.0, 5.0);
    const ScoreResult r = checked.score(bunch, start, map, position, 0.0);
    int scoring = 0;
    for (int c = 0; c < bunch.candidates(); ++c) {
      const double peak = bunch.peakSpeed(start, c);
      EXPECT_NEAR(peak, densePeakSpeed(bunch.firstStep(start, c)), 0.01) << c;
      if (r.matrix(c / 9, c % 9) == 0.0) continue;
      ++scoring;
      EXPECT_LE(densePeakSpeed(bunch.firstStep(start, c)), 5.0 + 1e-3) << c;
    }
    EXPECT_GT(scoring, 0);  // straight ahead always stays at v
    EXPECT_GT(bunch.peakSpeed(start, bunch.index(4, 4)), 4.999);
    EXPECT_EQ(r.killed.speed + r.killed.acceleration + static_cast<std::uint64_t>(scoring), 81u);
  }
}

TEST_F(PeacockScorerTest, KillCountsNameTheFirstRuleThatKilledEachCandidate) {
  // All unknown: unknown first-step points kill everything.
  PeacockParams p = params;
  p.unknown_first_step_blocks = true;
  ScoreResult r = run(p);
  EXPECT_EQ(r.killed.first_step_unknown, 81u);
  EXPECT_EQ(r.killed.total(), 81u);
  // A flight volume around the vehicle only: every first step leaves it.
  env::Aabb box;
  box.min = position.array() - 1.0;
  box.max = position.array() + 1.0;
  r = run(params, 0.35, {box});
  EXPECT_EQ(r.killed.flight_volume, 81u);
  EXPECT_EQ(r.killed.total(), 81u);
  // The acceleration check counts before any point is looked at.
  PeacockParams accel = params;
  accel.acceleration_check = true;
  r = run(accel, 0.35, {}, 0.0, BunchStart::cruise, 10.0);
  EXPECT_EQ(r.killed.acceleration, r.infeasible);
  EXPECT_EQ(r.killed.total(), r.infeasible);
  // An occupied cell on the straight branch of the straight candidate: with whole_candidate it
  // is a second-step kill, with branch_only no kill at all.
  PeacockParams deep = params;
  deep.search_depth = 16;
  deep.safety_check = false;
  markOccupied(map, position + Eigen::Vector3d(7.5, 0.0, 0.0));
  r = run(deep);
  EXPECT_GE(r.killed.second_step, 1u);
  EXPECT_EQ(r.matrix(4, 4), 0.0);
  EXPECT_EQ(r.killed.total(), r.killed.second_step);
  deep.second_step_occupied = SecondStepOccupied::branch_only;
  EXPECT_EQ(run(deep).killed.total(), 0u);
  // An occupied first-step point.
  markOccupied(map, position + Eigen::Vector3d(3.0, 0.0, 0.0));
  r = run(deep);
  EXPECT_GE(r.killed.first_step_occupied, 1u);
  EXPECT_EQ(r.killed.total(), r.killed.first_step_occupied);
}

TEST_F(PeacockScorerTest, StoppingPathMustBeClearBeyondTheFirstStep) {
  PeacockParams p = params;
  p.search_depth = 16;
  p.safety_check = false;
  // 1.5 m past the straight first step's end (5 m): on its 2.5 m stopping path, before the
  // second steps' own points reach it only on the straight branch.
  const std::span<const Eigen::Vector3d> stop = bunch.stoppingPoints(bunch.index(4, 4));
  ASSERT_FALSE(stop.empty());
  EXPECT_NEAR(stop.back().x(), 5.0 + 0.5 * 5.0 * p.recovery_brake_duration, 1e-9);
  markOccupied(map, position + Eigen::Vector3d(6.5, 0.0, 0.0));
  p.second_step_occupied = SecondStepOccupied::branch_only;
  EXPECT_GT(run(p).matrix(4, 4), 0.0);  // only the straight branch is dropped
  p.stopping_path_check = true;
  EXPECT_EQ(run(p).matrix(4, 4), 0.0);  // no room to stop
}

TEST_F(PeacockScorerTest, UnknownCellInAFirstStepSafetyBallBlocksWhenAsked) {
  PeacockParams p = params;
  p.unknown_first_step_blocks = true;
  p.search_depth = 16;
  // Every 0.5 m cell around the first steps known free, except one unknown cell beside the
  // straight path; second steps stay unknown.
  markFreeBox(map, position + Eigen::Vector3d(-1, -6, -4), position + Eigen::Vector3d(8, 6, 4),
              0.5);
  env::OccupancyMap holed(handMapParams());
  for (double x = -1; x <= 8; x += 0.5)
    for (double y = -6; y <= 6; y += 0.5)
      for (double z = -4; z <= 4; z += 0.5) {
        const Eigen::Vector3d q = position + Eigen::Vector3d(x, y, z);
        if ((q - (position + Eigen::Vector3d(3.0, 0.5, 0.0))).norm() > 0.1) markFree(holed, q);
      }
  std::swap(map, holed);
  const double with_hole_off = run(p).matrix(4, 4);
  EXPECT_GT(with_hole_off, 0.0);
  p.unknown_in_safety_ball_blocks = true;
  EXPECT_EQ(run(p).matrix(4, 4), 0.0);
  std::swap(map, holed);  // no hole: passes
  EXPECT_GT(run(p).matrix(4, 4), 0.0);
}

TEST_F(PeacockScorerTest, PointsAreRotatedByYawAndTranslated) {
  PeacockParams p = params;
  p.search_depth = 16;
  p.safety_check = false;
  position = Eigen::Vector3d(10.25, -4.75, 2.25);
  // Body (5, 0, 0) at yaw 90 deg is world (10.25, 0.25, 2.25).
  markOccupied(map, Eigen::Vector3d(10.25, 0.25, 2.25));
  EXPECT_EQ(run(p, 0.35, {}, std::numbers::pi / 2).matrix(4, 4), 0.0);
  EXPECT_GT(run(p, 0.35, {}, 0.0).matrix(4, 4), 0.0);
}

TEST_F(PeacockScorerTest, MatchesTheLiteralAlgorithmOnAClutteredMap) {
  // Seeded clutter: free and occupied leaves around the vehicle.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> x(-2, 12), y(-11, 11), z(-4, 4), u(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d q = position + Eigen::Vector3d(x(rng), y(rng), z(rng));
    if (u(rng) < 0.08) {
      markOccupied(map, q);
    } else {
      markFree(map, q);
    }
  }
  env::Aabb box;
  box.min = position + Eigen::Vector3d(-50, -50, -2.5);
  box.max = position + Eigen::Vector3d(50, 50, 2.5);
  const double yaw = 0.3;
  int nonzero = 0;
  for (const unsigned depth : {15u, 16u}) {
    for (const unsigned safety_depth : {15u, 16u}) {
      for (const bool safety : {false, true}) {
        for (const auto mode :
             {SecondStepOccupied::whole_candidate, SecondStepOccupied::branch_only}) {
          for (const bool unknown_blocks : {false, true}) {
            for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
              // The three later additions together, so the oracle checks them on the same map.
              for (const bool additions : {false, true}) {
                PeacockParams p = params;
                p.search_depth = depth;
                p.safety_search_depth = safety_depth;
                p.safety_check = safety;
                p.second_step_occupied = mode;
                p.unknown_first_step_blocks = unknown_blocks;
                p.unknown_in_safety_ball_blocks = additions;
                p.stopping_path_check = additions;
                p.acceleration_check = additions;
                const double limit = additions ? 10.0 : std::numeric_limits<double>::infinity();
                SCOPED_TRACE(testing::Message()
                             << depth << safety_depth << safety << static_cast<int>(mode)
                             << unknown_blocks << static_cast<int>(start) << additions);
                const ScoreResult r = run(p, 0.35, {box}, yaw, start, limit);  // vs the oracle
                nonzero += (r.matrix.array() > 0.0).count() > 0 ? 1 : 0;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_GT(nonzero, 0);  // the comparison is not vacuous
}

TEST_F(PeacockScorerTest, ScoringIsDeterministic) {
  markOccupied(map, position + Eigen::Vector3d(4.0, 1.0, 0.5));
  PeacockScorer scorer(params, 0.35, {});
  const ScoreResult a = scorer.score(bunch, BunchStart::cruise, map, position, 0.1);
  const ScoreResult b = scorer.score(bunch, BunchStart::cruise, map, position, 0.1);
  EXPECT_TRUE((a.matrix.array() == b.matrix.array()).all());
  EXPECT_EQ(a.best_row, b.best_row);
  EXPECT_EQ(a.best_col, b.best_col);
  EXPECT_EQ(a.lookups, b.lookups);
}

// Issue 23 item 8: at v = max_speed = 5 m/s only the straight, level cruise step is within
// both limits, so the vehicle stopped at every turn. With time_scale every one is.
TEST_F(PeacockScorerTest, TimeScaledCruiseBunchKeepsManyCandidatesWithinTheLimitsInOpenSpace) {
  // Open space: every cell the first steps, their safety balls and stopping paths touch known
  // free (the defaults block on unknown first-step cells); the second steps may see unknown.
  markFreeBox(map, position + Eigen::Vector3d(-1.5, -8, -4.5),
              position + Eigen::Vector3d(8.5, 8, 4.5), 0.5);
  PeacockParams defaults;  // every addition on, limit_rule time_scale, at Table 2's 5 m/s, T 1 s
  defaults.speed = 5.0;
  defaults.period = 1.0;
  PeacockParams kill = defaults;
  kill.limit_rule = LimitRule::kill;
  const auto count = [&](const PeacockParams& p) {
    const PeacockBunch b(p, 0.5, 5.0, 10.0);
    PeacockScorer scorer(p, 0.35, {}, 10.0, 5.0);
    const ScoreResult r = scorer.score(b, BunchStart::cruise, map, position, 0.0);
    int within = 0;
    for (int c = 0; c < b.candidates(); ++c) {
      if (r.matrix(c / 9, c % 9) == 0.0) continue;
      EXPECT_LE(b.peakSpeed(BunchStart::cruise, c), 5.0 * (1 + 1e-9)) << c;
      EXPECT_LE(b.peakAcceleration(BunchStart::cruise, c), 10.0) << c;
      ++within;
    }
    EXPECT_EQ(r.killed.first_step_occupied + r.killed.first_step_unknown + r.killed.flight_volume +
                  r.killed.stopping_path + r.killed.second_step,
              0u);  // open space kills nothing by the map
    return std::pair{within, r.killed.speed + r.killed.acceleration};
  };
  const auto [scaled, scaled_killed] = count(defaults);
  const auto [killed, kill_killed] = count(kill);
  EXPECT_EQ(killed, 1);  // straight and level only
  EXPECT_EQ(kill_killed, 80u);
  EXPECT_EQ(scaled, 81);
  EXPECT_EQ(scaled_killed, 0u);
}

}  // namespace
}  // namespace peacock::planners
