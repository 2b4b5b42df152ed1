#include "planners/peacock/peacock_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace peacock::planners {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed tree depth

// Median of sorted values; an even count's half-integer mean is rounded toward centre.
int medianTowardCentre(std::vector<int>& v, double centre) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n % 2 == 1) return v[n / 2];
  const int sum = v[n / 2 - 1] + v[n / 2];
  if (sum % 2 == 0) return sum / 2;
  const int lo = (sum - 1) / 2;  // sum > 0 here: both values >= 0 and not both 0
  const int hi = lo + 1;
  return std::abs(hi - centre) < std::abs(lo - centre) ? hi : lo;
}

}  // namespace

BestCell selectBest(const Eigen::MatrixXd& scores) {
  BestCell best;
  if (scores.size() == 0) return best;
  best.score = scores.maxCoeff();
  std::vector<std::pair<int, int>> tied;
  for (int r = 0; r < scores.rows(); ++r) {
    for (int c = 0; c < scores.cols(); ++c) {
      if (scores(r, c) == best.score) tied.emplace_back(r, c);
    }
  }
  best.tied = static_cast<int>(tied.size());
  if (tied.size() == 1) {
    best.row = tied.front().first;
    best.col = tied.front().second;
    return best;
  }
  const double centre_row = 0.5 * static_cast<double>(scores.rows() - 1);
  const double centre_col = 0.5 * static_cast<double>(scores.cols() - 1);
  std::vector<int> rows, cols;
  for (const auto& [r, c] : tied) {
    rows.push_back(r);
    cols.push_back(c);
  }
  const int median_row = medianTowardCentre(rows, centre_row);
  const int median_col = medianTowardCentre(cols, centre_col);
  // Nearest tied cell to the median (itself when it is tied); row-major order breaks the rest.
  double best_distance = std::numeric_limits<double>::infinity();
  double best_centre = std::numeric_limits<double>::infinity();
  for (const auto& [r, c] : tied) {
    const double d = std::pow(r - median_row, 2) + std::pow(c - median_col, 2);
    const double centre = std::pow(r - centre_row, 2) + std::pow(c - centre_col, 2);
    if (d < best_distance || (d == best_distance && centre < best_centre)) {
      best_distance = d;
      best_centre = centre;
      best.row = r;
      best.col = c;
    }
  }
  return best;
}

PeacockScorer::PeacockScorer(const PeacockParams& params, double vehicle_radius,
                             std::vector<env::Aabb> flight_volume, double max_acceleration,
                             double max_speed)
    : params_(params),
      safety_radius_(params.safety_check ? vehicle_radius + params.safety_margin : 0.0),
      max_acceleration_(params.acceleration_check ? max_acceleration
                                                  : std::numeric_limits<double>::infinity()),
      // A straight step flies at exactly v; the tolerance keeps rounding from blocking it.
      max_speed_(params.speed_check ? max_speed * (1.0 + 1e-9)
                                    : std::numeric_limits<double>::infinity()),
      flight_volume_(params.flight_volume_check ? std::move(flight_volume)
                                                : std::vector<env::Aabb>{}) {}

void PeacockScorer::CellGrid::reset(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                    double resolution) {
  // Cell size at depth d: resolution * 2^(16 - d), the same as OctoMap's key arithmetic.
  cell_size = resolution * std::ldexp(1.0, kTreeDepth - static_cast<int>(depth));
  for (int a = 0; a < 3; ++a) {
    origin(a) = static_cast<int>(std::floor(lo(a) / cell_size));
    size(a) = static_cast<int>(std::floor(hi(a) / cell_size)) - origin(a) + 1;
  }
  const std::size_t cells = static_cast<std::size_t>(size.x()) *
                            static_cast<std::size_t>(size.y()) * static_cast<std::size_t>(size.z());
  if (cache.size() < cells) cache.resize(cells);
  std::fill(cache.begin(), cache.begin() + static_cast<std::ptrdiff_t>(cells), std::uint8_t{0});
}

Eigen::Vector3i PeacockScorer::CellGrid::indexOf(const Eigen::Vector3d& q) const {
  const double inv_size = 1.0 / cell_size;
  Eigen::Vector3i i;
  for (int a = 0; a < 3; ++a) {
    i(a) = static_cast<int>(std::floor(static_cast<double>(static_cast<float>(q(a))) * inv_size));
  }
  return i;
}

std::uint8_t PeacockScorer::cell(const env::OccupancyMap& map, CellGrid& grid,
                                 const Eigen::Vector3i& index, ScoreResult& r) {
  ++r.cell_queries;
  const Eigen::Vector3i local = index - grid.origin;
  const bool cached = (local.array() >= 0).all() && (local.array() < grid.size.array()).all();
  std::size_t slot = 0;
  if (cached) {
    slot = (static_cast<std::size_t>(local.z()) * static_cast<std::size_t>(grid.size.y()) +
            static_cast<std::size_t>(local.y())) *
               static_cast<std::size_t>(grid.size.x()) +
           static_cast<std::size_t>(local.x());
    if (grid.cache[slot] != 0) return grid.cache[slot];
  }
  // Query at the cell centre: unambiguous whatever the float rounding of the point was.
  const Eigen::Vector3d centre = (index.cast<double>().array() + 0.5) * grid.cell_size;
  ++r.lookups;
  const auto value = static_cast<std::uint8_t>(1 + static_cast<int>(map.state(centre, grid.depth)));
  if (cached) grid.cache[slot] = value;
  return value;
}

PeacockScorer::Point PeacockScorer::classify(const env::OccupancyMap& map, const Eigen::Vector3d& p,
                                             bool first_step, ScoreResult& r) {
  constexpr auto kUnknown =
      static_cast<std::uint8_t>(1 + static_cast<int>(env::CellState::unknown));
  constexpr auto kOccupied =
      static_cast<std::uint8_t>(1 + static_cast<int>(env::CellState::occupied));
  ++r.points;
  if (!env::withinFlightVolume(flight_volume_, p)) return Point::outside;
  const std::uint8_t state = cell(map, score_grid_, score_grid_.indexOf(p), r);
  if (state == kOccupied) return Point::occupied;
  if (state == kUnknown && first_step && params_.unknown_first_step_blocks)
    return Point::unknown_blocked;
  if (safety_radius_ > 0.0) {
    const double radius2 = safety_radius_ * safety_radius_;
    const double size = safety_grid_.cell_size;
    const Eigen::Vector3i lo = safety_grid_.indexOf(p.array() - safety_radius_);
    const Eigen::Vector3i hi = safety_grid_.indexOf(p.array() + safety_radius_);
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Eigen::Vector3i index(x, y, z);
          // Squared distance from p to the cell's cube.
          double d2 = 0.0;
          for (int a = 0; a < 3; ++a) {
            const double min = index(a) * size;
            const double gap = std::max({min - p(a), 0.0, p(a) - (min + size)});
            d2 += gap * gap;
          }
          if (d2 > radius2) continue;
          const std::uint8_t near = cell(map, safety_grid_, index, r);
          if (near == kOccupied) return Point::occupied;
          if (near == kUnknown && first_step && params_.unknown_in_safety_ball_blocks)
            return Point::unknown_blocked;
        }
      }
    }
  }
  return state == kUnknown ? Point::unknown : Point::free;
}

double PeacockScorer::gridPad(const env::OccupancyMap& map) const {
  const double coarse =
      map.params().resolution *
      std::ldexp(1.0, kTreeDepth - static_cast<int>(std::min(params_.search_depth,
                                                             params_.safety_search_depth)));
  return safety_radius_ + coarse;
}

void PeacockScorer::resetGrids(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                               const env::OccupancyMap& map) {
  score_grid_.depth = params_.search_depth;
  safety_grid_.depth = params_.safety_search_depth;
  score_grid_.reset(lo, hi, map.params().resolution);
  if (safety_radius_ > 0.0) safety_grid_.reset(lo, hi, map.params().resolution);
}

bool PeacockScorer::segmentClear(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const double pad = gridPad(map);
  resetGrids(a.cwiseMin(b).array() - pad, a.cwiseMax(b).array() + pad, map);
  ScoreResult r;
  const double length = (b - a).norm();
  const int steps =
      std::max(1, static_cast<int>(std::ceil(length / (0.25 * map.params().resolution))));
  for (int k = 1; k <= steps; ++k) {
    if (blocked(classify(map, a + (b - a) * (static_cast<double>(k) / steps), true, r)))
      return false;
  }
  return true;
}

ScoreResult PeacockScorer::score(const PeacockBunch& bunch, int start, const env::OccupancyMap& map,
                                 const Eigen::Vector3d& position, double yaw) {
  ScoreResult r;
  r.matrix = Eigen::MatrixXd::Zero(bunch.rows(), bunch.cols());

  // Local cache grids covering every point and its safety ball, plus one cell of slack.
  const double pad = gridPad(map);
  const Eigen::Vector3d lo =
      position + Eigen::Vector3d(-bunch.horizontalReach() - pad, -bunch.horizontalReach() - pad,
                                 bunch.minZ() - pad);
  const Eigen::Vector3d hi =
      position + Eigen::Vector3d(bunch.horizontalReach() + pad, bunch.horizontalReach() + pad,
                                 bunch.maxZ() + pad);
  resetGrids(lo, hi, map);

  // Body to world: rotate by yaw about z, then translate.
  const double cy = std::cos(yaw);
  const double sy = std::sin(yaw);
  auto world = [&](const Eigen::Vector3d& b) {
    return Eigen::Vector3d(position.x() + cy * b.x() - sy * b.y(),
                           position.y() + sy * b.x() + cy * b.y(), position.z() + b.z());
  };
  const double a = params_.score_free;
  const double b = params_.score_unknown;
  const bool whole = params_.second_step_occupied == SecondStepOccupied::whole_candidate;

  for (int c = 0; c < bunch.candidates(); ++c) {
    ++r.candidates;
    if (bunch.peakAcceleration(start, c) > max_acceleration_) {
      ++r.infeasible;
      ++r.killed.acceleration;
      continue;  // its matrix cell stays 0
    }
    if (bunch.peakSpeed(start, c) > max_speed_) {
      ++r.killed.speed;
      continue;
    }
    std::uint64_t* killed_by = nullptr;  // the rule that killed this candidate, if any
    const auto firstStepRule = [&](Point cls) {
      if (cls == Point::outside) return &r.killed.flight_volume;
      return cls == Point::occupied ? &r.killed.first_step_occupied : &r.killed.first_step_unknown;
    };
    double total = 0.0;
    for (const Eigen::Vector3d& p : bunch.firstStepPoints(start, c)) {
      const Point cls = classify(map, world(p), true, r);
      if (blocked(cls)) {
        killed_by = firstStepRule(cls);
        break;
      }
      total += cls == Point::free ? a : b;
    }
    if (killed_by == nullptr && params_.stopping_path_check) {
      for (const Eigen::Vector3d& p : bunch.stoppingPoints(c)) {
        if (blocked(classify(map, world(p), true, r))) {
          killed_by = &r.killed.stopping_path;
          break;
        }
      }
    }
    for (int branch = 0; killed_by == nullptr && branch < bunch.branches(); ++branch) {
      double sum = 0.0;
      bool branch_dead = false;
      for (const Eigen::Vector3d& p : bunch.secondStepPoints(start, c, branch)) {
        const Point cls = classify(map, world(p), false, r);
        if (blocked(cls)) {
          branch_dead = true;
          if (whole) killed_by = &r.killed.second_step;
          break;
        }
        sum += cls == Point::free ? a : b;
      }
      if (!branch_dead) total += sum;
    }
    if (killed_by != nullptr) ++*killed_by;
    r.matrix(c / bunch.cols(), c % bunch.cols()) = killed_by != nullptr ? 0.0 : total;
  }

  const BestCell best = selectBest(r.matrix);
  r.best_row = best.row;
  r.best_col = best.col;
  r.max_score = best.score;
  r.tied = best.tied;
  return r;
}

}  // namespace peacock::planners
