#pragma once

#include <string>

#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_record.hpp"

namespace peacock::metrics {

/// The per-episode JSON document (design.md "Results schema"). Deterministic: equal records
/// and build give byte-identical text.
std::string episodeJson(const EpisodeRecord& record, const BuildInfo& build);

/// The measured costs of an episode as JSON (varies run to run, so kept in its own file).
std::string timingJson(const EpisodeTiming& timing);

}  // namespace peacock::metrics
