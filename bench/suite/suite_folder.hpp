#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace peacock::bench {

/// What a suite writes into its --out folder, and nothing else: `suite run --overwrite` removes
/// only these entries, and the report covers only the episodes the suite lists now.
///
/// Owned names: suite_name.txt (the marker), suite.yaml (the recorded suite file),
/// episode_ids.txt (the episodes of the suite as last run or planned), episodes/, plots/, the
/// report's table.md, table.csv, episodes.csv, timing.md, tuning.md, build.txt and
/// ompl_benchmark.*.log, the .writing/ folders of an interrupted atomic write, and suite.lock
/// (bench/suite/suite_folder_lock.hpp; never removed).
bool isSuiteOwnedName(const std::string& name);

/// The entries of `dir` a suite did not write, sorted (empty when `dir` does not exist).
std::vector<std::string> foreignEntries(const std::filesystem::path& dir);

/// Removes every suite-owned entry of `dir` except `keep` (the input suite file, when it lies
/// inside `dir`): a user's other files stay. Returns how many entries were removed.
std::size_t removeSuiteOwnedEntries(const std::filesystem::path& dir,
                                    const std::filesystem::path& keep);

/// DIR/episode_ids.txt: one episode id per line, written atomically.
void writeEpisodeIds(const std::filesystem::path& dir, const std::vector<std::string>& ids);

/// The ids DIR/episode_ids.txt lists; empty when the file does not exist (a folder from before
/// it was written, or a committed results folder): then every episode folder counts.
/// Throws env::InputError for a malformed file.
std::set<std::string> readEpisodeIds(const std::filesystem::path& dir);

}  // namespace peacock::bench
