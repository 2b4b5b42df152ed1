#include "bench/suite/suite_folder.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "env/core/input_error.hpp"
#include "metrics/io/atomic_file.hpp"

namespace peacock::bench {
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 13> kOwnedNames = {
    "suite_name.txt", "suite.yaml", "episode_ids.txt", "episodes",  "plots",
    "table.md",       "table.csv",  "episodes.csv",    "timing.md", "tuning.md",
    "build.txt",      ".writing",   "suite.lock"};

}  // namespace

bool isSuiteOwnedName(const std::string& name) {
  if (std::find(kOwnedNames.begin(), kOwnedNames.end(), name) != kOwnedNames.end()) return true;
  return name.starts_with("ompl_benchmark.") && name.ends_with(".log");
}

std::vector<std::string> foreignEntries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!isSuiteOwnedName(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t removeSuiteOwnedEntries(const fs::path& dir, const fs::path& keep) {
  std::error_code ec;
  std::vector<fs::path> owned;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec))
    if (isSuiteOwnedName(entry.path().filename().string()) &&
        entry.path().filename() != "suite.lock")  // the running suite's (SuiteFolderLock)
      owned.push_back(entry.path());
  std::size_t removed = 0;
  for (const fs::path& path : owned) {
    std::error_code same_ec;
    if (!keep.empty() && fs::exists(keep, same_ec) && fs::equivalent(path, keep, same_ec))
      continue;  // the suite file being run: never removed
    fs::remove_all(path);
    ++removed;
  }
  return removed;
}

void writeEpisodeIds(const fs::path& dir, const std::vector<std::string>& ids) {
  std::string text;
  for (const std::string& id : ids) text += id + "\n";
  metrics::writeFileAtomically(dir / "episode_ids.txt", text);
}

std::set<std::string> readEpisodeIds(const fs::path& dir) {
  const fs::path file = dir / "episode_ids.txt";
  std::set<std::string> ids;
  std::error_code ec;
  if (!fs::exists(file, ec)) return ids;
  std::ifstream in(file);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    // An id is one path component (metrics::episodeId): anything else was not written by us.
    if (line.empty() || line == "." || line == ".." || line.find('/') != std::string::npos)
      throw env::InputError(file.string(), number, "episode id",
                            "expected one episode folder name per line, got '" + line + "'");
    ids.insert(line);
  }
  if (ids.empty())
    throw env::InputError(file.string(), 0, "episode id", "expected at least one episode id");
  return ids;
}

}  // namespace peacock::bench
