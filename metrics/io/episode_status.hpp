#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace peacock::metrics {

/// How an episode ended: one name per outcome, the same in episode.json, the tables, the
/// claims and scripts/plot_suite.py (a test keeps the script's and docs/cli.md's lists equal
/// to this one). The first seven come from the episode loop, the last three from the suite
/// engine when the episode's process did not finish.
enum class EpisodeStatus {
  goal_reached,
  crashed,
  time_limit,
  exploration_complete,  // the planner found nothing informative left
  no_feasible_move,      // every candidate was infeasible: not the same as exploration_complete
  planner_failed,
  diverged,
  process_crashed,  // killed by a signal
  wall_limit,       // killed at the suite's episode_wall_limit_s
  process_failed,   // exited non-zero
};

/// Every status, in the order tables list them.
inline constexpr std::array<EpisodeStatus, 10> kEpisodeStatuses = {
    EpisodeStatus::goal_reached,     EpisodeStatus::crashed,
    EpisodeStatus::time_limit,       EpisodeStatus::exploration_complete,
    EpisodeStatus::no_feasible_move, EpisodeStatus::planner_failed,
    EpisodeStatus::diverged,         EpisodeStatus::process_crashed,
    EpisodeStatus::wall_limit,       EpisodeStatus::process_failed};

constexpr const char* toString(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::goal_reached:
      return "goal_reached";
    case EpisodeStatus::crashed:
      return "crashed";
    case EpisodeStatus::time_limit:
      return "time_limit";
    case EpisodeStatus::exploration_complete:
      return "exploration_complete";
    case EpisodeStatus::no_feasible_move:
      return "no_feasible_move";
    case EpisodeStatus::planner_failed:
      return "planner_failed";
    case EpisodeStatus::diverged:
      return "diverged";
    case EpisodeStatus::process_crashed:
      return "process_crashed";
    case EpisodeStatus::wall_limit:
      return "wall_limit";
    case EpisodeStatus::process_failed:
      return "process_failed";
  }
  return "unknown";
}

/// The status a recorded name stands for; nullopt for a name that is none of them.
std::optional<EpisodeStatus> parseEpisodeStatus(std::string_view name);

/// Whether a recorded status string is `status`.
inline bool isStatus(const std::string& recorded, EpisodeStatus status) {
  return recorded == toString(status);
}

}  // namespace peacock::metrics
