#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace peacock::planners {

/// Targets no path reached, excluded for a while: a classic frontier failure is retrying an
/// unreachable frontier forever. Entries are balls (centre, radius) with an expiry time in
/// sim time, since clusters and their viewpoints are rebuilt each cycle and move slightly.
class FrontierBlacklist {
 public:
  FrontierBlacklist(double radius, double duration) : radius_(radius), duration_(duration) {}

  /// Excludes the ball around p until now + duration.
  void add(const Eigen::Vector3d& p, double now);
  /// True when p lies in a ball whose expiry is after now.
  bool contains(const Eigen::Vector3d& p, double now) const;
  /// Drops the entries that expired by now.
  void expire(double now);
  std::size_t size() const { return entries_.size(); }
  void clear() { entries_.clear(); }

 private:
  struct Entry {
    Eigen::Vector3d centre;
    double until;
  };
  double radius_;
  double duration_;
  std::vector<Entry> entries_;
};

}  // namespace peacock::planners
