#include "env/scenario/scenario_key_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace peacock::env {
namespace {

TEST(ScenarioKeyTable, ListsEverySectionKeyWithItsDefault) {
  const std::string table = scenarioKeyTable();
  EXPECT_EQ(table.rfind("| key | default | meaning |\n|---|---|---|\n", 0), 0u);
  EXPECT_NE(table.find("| `vehicle.max_speed` | 5 | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `vehicle.max_yaw_rate_deg` | 180 | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `camera.mount_translation` | [0, 0, 0] | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `map.range_model` | euclidean | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `lidar.beams` | 16 | "), std::string::npos) << table;
}

// docs/scenarios.md holds the generated table, so a key added to the lists cannot go undocumented.
TEST(ScenarioKeyTable, TheScenarioDocHoldsTheGeneratedTable) {
  const std::filesystem::path page =
      std::filesystem::path(PEACOCK_SOURCE_DIR) / "docs" / "scenarios.md";
  std::ifstream in(page);
  ASSERT_TRUE(in) << page;
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin = "<!-- scenario key table: begin -->\n";
  const auto from = doc.find(begin);
  const auto to = doc.find("<!-- scenario key table: end -->");
  ASSERT_NE(from, std::string::npos) << page;
  ASSERT_NE(to, std::string::npos) << page;
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), scenarioKeyTable())
      << page << " is stale; the table between its markers must read:\n"
      << scenarioKeyTable();
}

}  // namespace
}  // namespace peacock::env
