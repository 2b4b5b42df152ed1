// Deterministic mutation testing of every input loader (issue 14): the project's own files,
// mutated by a seeded generator, must load or be refused with env::InputError, never crash,
// hang or throw anything else. (The libFuzzer targets under tests/fuzz/ do the same with
// coverage guidance when built with -DPEACOCK_FUZZ=ON; this runs in every test pass.)
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "bench/suite/suite_file.hpp"
#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"
#include "env/scenario/scenario.hpp"
#include "env/trajectory/waypoint_path.hpp"
#include "env/world/world_loader.hpp"
#include "planners/planner_registry.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Tokens worth inserting: boundary numbers, YAML and XML structure.
const std::vector<std::string> kTokens = {"1e300",
                                          "-1e300",
                                          "1e-320",
                                          "-1",
                                          "0",
                                          "2147483647",
                                          "18446744073709551616",
                                          ".nan",
                                          ".inf",
                                          "nan",
                                          "[",
                                          "]",
                                          "{",
                                          "}",
                                          ":",
                                          "\n",
                                          ",",
                                          "- ",
                                          "&a ",
                                          "*a",
                                          "!!binary ",
                                          "\"",
                                          "'",
                                          "#",
                                          "1e9",
                                          "0.0001",
                                          "<",
                                          ">",
                                          "</",
                                          "/>",
                                          "<model name='m'>",
                                          "<include><uri>model://crate</uri></include>",
                                          "<box><size>1 1 1</size></box>",
                                          "<pose>1e300 0 0 0 0 0</pose>",
                                          "version=\"99.0\"",
                                          "<![CDATA[",
                                          "&amp;",
                                          "\t"};

// One mutation of text: delete, insert a token or a byte, duplicate or swap a range.
std::string mutated(std::string text, std::mt19937_64& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t size = text.size();
    const std::size_t at = size == 0 ? 0 : rng() % size;
    const std::size_t span = 1 + rng() % 16;
    switch (rng() % 5) {
      case 0:
        text.erase(at, span);
        break;
      case 1:
        text.insert(at, kTokens[rng() % kTokens.size()]);
        break;
      case 2:
        text.insert(at, 1, static_cast<char>(rng() % 256));
        break;
      case 3:
        text.insert(at, text.substr(at, span));
        break;
      default:
        if (size > 0) text[at] = static_cast<char>("0123456789.-e \n:"[rng() % 16]);
    }
  }
  return text;
}

// Feeds count mutations of seed_text, written to a file, to load; anything but success or
// InputError fails the test with the input that caused it.
void mutateAndLoad(const std::string& seed_text, const std::string& extension, int count,
                   std::uint64_t seed, const std::function<void(const fs::path&)>& load) {
  std::mt19937_64 rng(seed);
  const fs::path file = testing::uniqueTempPath("peacock_mutation", extension);
  int refused = 0;
  for (int i = 0; i < count; ++i) {
    const std::string text = mutated(seed_text, rng);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    try {
      load(file);
    } catch (const env::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input " << i << " threw " << typeid(e).name() << ": " << e.what()
                    << "\n--- input ---\n"
                    << text;
    }
  }
  fs::remove(file);
  EXPECT_GT(refused, 0);  // the mutations do reach the checks
}

TEST(InputMutation, ScenarioYaml) {
  std::string text = readFile(PEACOCK_SOURCE_DIR "/env/scenarios/paper_maze.yaml");
  mutateAndLoad(text, ".yaml", 600, 14, [](const fs::path& file) { env::loadScenario(file); });
}

TEST(InputMutation, SdfWorld) {
  // The corridor world (8 models) and an include of the test crate model.
  const std::string models = PEACOCK_SOURCE_DIR "/tests/env/data/models";
  std::string text = readFile(PEACOCK_SOURCE_DIR "/env/worlds/l_corridor.world");
  text.insert(text.rfind("</world>"), "<include><uri>model://crate</uri></include>\n");
  mutateAndLoad(text, ".world", 150, 14,
                [&](const fs::path& file) { env::loadWorld(file, {models}); });
}

TEST(InputMutation, PlannerParameters) {
  const std::map<std::string, std::string> texts = {
      {"peacock",
       "speed: 3\nperiod: 1\nyaw_count: 9\npitch_count: 9\nbranch_count: 7\n"
       "sample_spacing: 0.5\nsearch_depth: 15\n"},
      {"rrt", "extension_range: 1\ninitial_nodes: 15\ncutoff_nodes: 200\nmax_samples: 5000\n"},
      {"rrtstar", "extension_range: 1\ninitial_nodes: 15\ncutoff_nodes: 200\nmax_samples: 5000\n"},
      {"frontier",
       "cluster_min_cells: 10\nviewpoint_radius_count: 4\nviewpoint_angle_count: 24\n"
       "viewpoint_yaw_count: 24\n"},
      {"mbp",
       "levels: 7\nfirst_level_samples: 15\nlater_level_samples: 2\nbranch_limit: 4\n"
       "max_sampling_iters: 90\nstep_time: 0.25\ngain_azimuth_step_deg: 5\n"}};
  for (const std::string& name : planners::plannerNames()) {
    ASSERT_TRUE(texts.contains(name)) << name;
    mutateAndLoad(texts.at(name), ".yaml", 200, 14, [&](const fs::path& file) {
      const YAML::Node node = env::loadYamlFile(file.string());
      env::YamlFields fields(node, file.string());
      planners::createPlanner(name, fields);
    });
  }
}

TEST(InputMutation, WaypointCsv) {
  const std::string text =
      readFile(PEACOCK_SOURCE_DIR "/env/scenarios/first_corridor_waypoints.csv");
  mutateAndLoad(text, ".csv", 600, 14, [](const fs::path& file) {
    const auto points = env::loadWaypoints(file);
    env::waypointTrajectory(points, 2.0);
  });
}

TEST(InputMutation, SuiteFile) {
  // Beside the corridor scenario so its relative scenario path resolves.
  const fs::path dir = testing::uniqueTempPath("peacock_mutation_suite");
  fs::create_directories(dir);
  fs::copy_file(PEACOCK_SOURCE_DIR "/env/scenarios/l_corridor.yaml", dir / "l_corridor.yaml");
  std::string scenario = readFile(dir / "l_corridor.yaml");
  const std::string relative = "world: ../worlds/l_corridor.world";
  ASSERT_NE(scenario.find(relative), std::string::npos);
  scenario.replace(scenario.find(relative), relative.size(),
                   "world: " PEACOCK_SOURCE_DIR "/env/worlds/l_corridor.world");
  std::ofstream(dir / "l_corridor.yaml", std::ios::trunc) << scenario;
  const std::string text =
      "name: m\nscenarios: [l_corridor.yaml]\nplanners:\n  - {name: peacock, params: {speed: [2, "
      "3]}}\n  - {name: rrt}\nmodes: [kinematic]\nseeds: 3\ntime_limit: 20\n";
  std::mt19937_64 rng(14);
  int refused = 0;
  for (int i = 0; i < 200; ++i) {
    const std::string input = mutated(text, rng);
    std::ofstream(dir / "suite.yaml", std::ios::trunc) << input;
    try {
      loadSuiteFile(dir / "suite.yaml");
    } catch (const env::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input " << i << " threw " << e.what() << "\n--- input ---\n" << input;
    }
  }
  fs::remove_all(dir);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace peacock::bench
