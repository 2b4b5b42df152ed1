#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "planners/peacock/peacock_bunch.hpp"
#include "planners/peacock/peacock_params.hpp"

namespace peacock::planners {

/// Candidates of one cycle killed, by the first rule that killed each. A candidate that no rule
/// killed is feasible; it scores 0 only if it has nothing worth a point (score_free = 0 and
/// every point known free).
struct KillCounts {
  std::uint64_t acceleration = 0;         // first step's peak acceleration over the limit
  std::uint64_t speed = 0;                // first step's peak speed over max_speed
  std::uint64_t flight_volume = 0;        // a first-step point outside the flight volume
  std::uint64_t first_step_occupied = 0;  // a first-step point occupied or near an occupied cell
  std::uint64_t first_step_unknown = 0;   // a first-step point unknown or near an unknown cell
  std::uint64_t stopping_path = 0;        // a point of the stopping path beyond the first step
  std::uint64_t second_step = 0;          // a blocked second-step point (whole_candidate only)

  std::uint64_t total() const {
    return acceleration + speed + flight_volume + first_step_occupied + first_step_unknown +
           stopping_path + second_step;
  }
};

/// Result of one Algorithm 1 cycle.
struct ScoreResult {
  Eigen::MatrixXd matrix;  // rows x cols = yaw x pitch (Eq. 4 indices i, j)
  int best_row = -1;
  int best_col = -1;
  double max_score = 0.0;
  int tied = 0;                    // cells that share max_score
  std::uint64_t lookups = 0;       // OccupancyMap::state() calls (octree searches)
  std::uint64_t cell_queries = 0;  // cell states needed (centre + safety ball), cached or not
  std::uint64_t points = 0;        // sample points classified
  std::uint64_t candidates = 0;    // first-step candidates scored
  std::uint64_t infeasible = 0;    // of them, blocked by the acceleration check (no map lookups)
  KillCounts killed;  // of them, killed by each rule (infeasible = killed.acceleration)
};

/// Cell of the score matrix picked by Algorithm 1 lines 10-13.
struct BestCell {
  int row = -1;
  int col = -1;
  double score = 0.0;
  int tied = 0;
};

/// Arg-max with the paper's tie rule. Lines 11-13 say "if size(Max_score) > 2"; we read it as
/// "if more than one cell has the maximum" (with exactly two tied cells the literal reading
/// would pick whichever find() met first, an order the paper does not define). Then
/// best_row = median of the tied cells' rows and best_col = median of their columns (with
/// repetition). An even count's median is the mean of the two middle values; a half-integer
/// mean is rounded toward the grid centre (straight ahead / level), which keeps the rule
/// mirror-symmetric. If that (row, col) is not itself a tied cell (e.g. it scores 0), the tied
/// cell nearest to it in index space is taken; equal distances go to the cell nearer the grid
/// centre, then the first in row-major order. Scores are compared exactly (see
/// PeacockParams::score_free for why that is sound).
BestCell selectBest(const Eigen::MatrixXd& scores);

/// Scores the precomputed bunch against the occupancy map exactly as Algorithm 1, plus the
/// documented additions of PeacockParams (safety ball, flight volume, unknown-blocks option).
///
/// Each body-frame point is rotated by the current yaw (about z only) and translated to the
/// current position, then classified at params.search_depth:
///  - blocked: its cell is occupied, or an occupied cell intersects its safety ball (when
///    safety_check; for a first-step point also an unknown one with
///    unknown_in_safety_ball_blocks), or it is outside the flight volume (when flight_volume_check
///    and the volume is not empty), or it is an unknown first-step point with
///    unknown_first_step_blocks;
///  - a whole candidate is blocked when a point of its stopping path (stopping_path_check) is
///    blocked by the first-step tests; these points add nothing to the score;
///  - a whole candidate is blocked, before any lookup, when acceleration_check is on and its
///    first step's peak acceleration exceeds max_acceleration, or when speed_check is on and
///    its first step's peak speed exceeds max_speed;
///  - otherwise free (+a) or unknown (+b).
/// A blocked first-step point sets its candidate to 0 for good. A blocked second-step point
/// does the same (whole_candidate) or drops only that branch's sum (branch_only). Second-step
/// points add to their parent first step. Points of an already-zeroed candidate are skipped:
/// they cannot change its score, so the scores equal those of a loop over every point that
/// keeps a killed candidate at 0. (Algorithm 1 as printed resets the score to 0 and keeps
/// adding the candidate's later points; docs/paper_fidelity.md names that third reading.)
/// ScoreResult::killed counts each killed candidate under the first rule that killed it.
///
/// Cell states are cached per cycle in a dense local grid around the vehicle, so a cell shared
/// by many points (all candidates start together) costs one octree search.
class PeacockScorer {
 public:
  /// vehicle_radius: PlannerContext::vehicle_radius (the ball is radius + safety_margin);
  /// max_acceleration: PlannerContext::max_acceleration, used when params.acceleration_check;
  /// max_speed: PlannerContext::max_speed, used when params.speed_check.
  PeacockScorer(const PeacockParams& params, double vehicle_radius,
                std::vector<env::Aabb> flight_volume,
                double max_acceleration = std::numeric_limits<double>::infinity(),
                double max_speed = std::numeric_limits<double>::infinity());

  /// Scores the first steps of start level `level` (PeacockBunch::levels()) with their second
  /// steps (those after each step's own end state).
  ScoreResult score(const PeacockBunch& bunch, int level, const env::OccupancyMap& map,
                    const Eigen::Vector3d& position, double yaw);
  ScoreResult score(const PeacockBunch& bunch, BunchStart start, const env::OccupancyMap& map,
                    const Eigen::Vector3d& position, double yaw) {
    return score(bunch, bunch.level(start), map, position, yaw);
  }

  /// Whether every point of the straight segment from a to b (at most a quarter of the map
  /// resolution apart, b included) passes the first-step tests: inside the flight volume,
  /// known free, and (safety_check) no occupied or, with unknown_in_safety_ball_blocks,
  /// unknown cell within the safety ball. The recovery's vertical moves use it. Clears the
  /// per-cycle cache.
  bool segmentClear(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b);

 private:
  // The cache grids' margin around what a score or check reads: the safety ball and one coarse
  // cell of slack.
  double gridPad(const env::OccupancyMap& map) const;
  // Both cache grids cleared over [lo, hi], at the scorer's depths.
  void resetGrids(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  const env::OccupancyMap& map);
  // A point is free, unknown (both score), or blocked by one of three causes.
  enum class Point : std::uint8_t { free, unknown, outside, occupied, unknown_blocked };
  static bool blocked(Point p) { return p != Point::free && p != Point::unknown; }
  // Dense per-cycle cache of cell states at one octree depth around the vehicle.
  // Cache values: 0 = not looked up yet, else 1 + CellState.
  struct CellGrid {
    unsigned depth = 16;
    double cell_size = 0.0;
    Eigen::Vector3i origin = Eigen::Vector3i::Zero();
    Eigen::Vector3i size = Eigen::Vector3i::Zero();
    std::vector<std::uint8_t> cache;
    // Covers [lo, hi] with cells of this depth; clears the cache.
    void reset(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double resolution);
    // Same discretisation as OctoMap's coordToKey (float coordinates, floor).
    Eigen::Vector3i indexOf(const Eigen::Vector3d& q) const;
  };
  std::uint8_t cell(const env::OccupancyMap& map, CellGrid& grid, const Eigen::Vector3i& index,
                    ScoreResult& r);
  Point classify(const env::OccupancyMap& map, const Eigen::Vector3d& p, bool first_step,
                 ScoreResult& r);

  PeacockParams params_;
  double safety_radius_;     // 0 when the safety check is off
  double max_acceleration_;  // +infinity when the acceleration check is off
  double max_speed_;         // +infinity when the speed check is off
  std::vector<env::Aabb> flight_volume_;
  // Per-cycle state (preallocated; reused across cycles): the scoring cells at search_depth
  // and the safety-ball cells at safety_search_depth.
  CellGrid score_grid_;
  CellGrid safety_grid_;
};

}  // namespace peacock::planners
