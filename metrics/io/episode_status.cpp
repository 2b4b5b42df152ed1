#include "metrics/io/episode_status.hpp"

namespace peacock::metrics {

std::optional<EpisodeStatus> parseEpisodeStatus(std::string_view name) {
  for (const EpisodeStatus status : kEpisodeStatuses)
    if (name == toString(status)) return status;
  return std::nullopt;
}

}  // namespace peacock::metrics
