#include "metrics/io/episode_status.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace peacock::metrics {
namespace {

std::vector<std::string> allNames() {
  std::vector<std::string> names;
  for (const EpisodeStatus status : kEpisodeStatuses) names.emplace_back(toString(status));
  return names;
}

std::string readText(const std::string& relative) {
  std::ifstream in(std::filesystem::path(PEACOCK_SOURCE_DIR) / relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(EpisodeStatus, EveryStatusHasItsOwnNameAndParsesBack) {
  const std::vector<std::string> names = allNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const EpisodeStatus status : kEpisodeStatuses) {
    EXPECT_NE(std::string(toString(status)), "unknown");
    EXPECT_EQ(parseEpisodeStatus(toString(status)), status);
  }
  EXPECT_EQ(parseEpisodeStatus("goal reached"), std::nullopt);
  EXPECT_TRUE(isStatus("no_feasible_move", EpisodeStatus::no_feasible_move));
  EXPECT_FALSE(isStatus("no_feasible_move", EpisodeStatus::exploration_complete));
}

// The plots colour each outcome; a status missing there would be drawn without a legend entry.
TEST(EpisodeStatus, ThePlotScriptColoursExactlyTheseStatuses) {
  const std::string script = readText("scripts/plot_suite.py");
  const auto begin = script.find("OUTCOME_COLOURS = {");
  ASSERT_NE(begin, std::string::npos);
  const std::string table = script.substr(begin, script.find('}', begin) - begin);
  std::vector<std::string> keys;
  const std::regex key("\"([a-z_]+)\":");
  for (std::sregex_iterator it(table.begin(), table.end(), key), end; it != end; ++it)
    keys.push_back((*it)[1]);
  EXPECT_EQ(keys, allNames());
}

TEST(EpisodeStatus, TheCliDocumentListsTheseStatusesInOrder) {
  const std::string doc = readText("docs/cli.md");
  const auto begin = doc.find("**Episode statuses**");
  ASSERT_NE(begin, std::string::npos);
  const std::string table =
      doc.substr(begin, doc.find("\n\n", doc.find("| status |", begin)) - begin);
  std::vector<std::string> rows;
  const std::regex row("\n\\| `([a-z_]+)` \\|");
  for (std::sregex_iterator it(table.begin(), table.end(), row), end; it != end; ++it)
    rows.push_back((*it)[1]);
  EXPECT_EQ(rows, allNames());
}

}  // namespace
}  // namespace peacock::metrics
