#include "planners/frontier/frontier_blacklist.hpp"

#include <algorithm>

namespace peacock::planners {

void FrontierBlacklist::add(const Eigen::Vector3d& p, double now) {
  entries_.push_back({p, now + duration_});
}

bool FrontierBlacklist::contains(const Eigen::Vector3d& p, double now) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) {
    return e.until > now && (e.centre - p).norm() <= radius_;
  });
}

void FrontierBlacklist::expire(double now) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.until <= now; }),
                 entries_.end());
}

}  // namespace peacock::planners
