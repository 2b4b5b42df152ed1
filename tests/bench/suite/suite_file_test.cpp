#include "bench/suite/suite_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "env/core/input_error.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

class SuiteFileTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const std::filesystem::path file = scenario_.dir() / "suite.yaml";
    std::ofstream(file) << text;
    return file;
  }
  // The InputError of loading text (or an empty error when it loads).
  env::InputError loadError(const std::string& text) {
    try {
      loadSuiteFile(write(text));
    } catch (const env::InputError& e) {
      return e;
    }
    ADD_FAILURE() << "loaded:\n" << text;
    return env::InputError("", 0, "", "");
  }
  testing::TempScenario scenario_;
};

const char* kGood =
    "name: grid\nscenarios: [scenario.yaml]\n"
    "planners:\n"
    "  - {name: peacock, label: P, params: {speed: [3, 4], safety_margin: 0.2, period: [1, 2]}}\n"
    "  - {name: peacock}\n"
    "modes: [kinematic, dynamic]\nseeds: [5, 7]\n"
    "start_jitter: {position: 0.5, yaw_deg: 10}\ncamera_noise: 0.01\ntime_limit: 20\n"
    "episode_wall_limit_s: 60\n";

TEST_F(SuiteFileTest, ExpandsGridsIntoLabelledVariantsOverModesAndSeeds) {
  const SuiteFile suite = loadSuiteFile(write(kGood));
  EXPECT_EQ(suite.name, "grid");
  EXPECT_EQ(suite.episode_wall_limit_s, 60.0);
  ASSERT_EQ(suite.episodes.size(), (4u + 1u) * 2u * 2u);
  const EpisodeSpec& first = suite.episodes[0];
  EXPECT_EQ(first.label, "P");
  EXPECT_EQ(first.variant, "speed=3,period=1");
  EXPECT_EQ(first.params_yaml, "{speed: 3, safety_margin: 0.2, period: 1}");
  EXPECT_EQ(first.mode, "kinematic");
  EXPECT_EQ(first.seed, 5u);
  EXPECT_EQ(first.scenario_name, "wall_test");
  EXPECT_EQ(first.id, "wall_test__P__speed=3_period=1__kinematic__seed5");
  EXPECT_EQ(suite.episodes[1].seed, 7u);
  EXPECT_EQ(suite.episodes[2].mode, "dynamic");
  EXPECT_EQ(suite.episodes[4].variant, "speed=3,period=2");  // the last key varies fastest
  EXPECT_EQ(suite.episodes[8].variant, "speed=4,period=1");
  const EpisodeSpec& plain = suite.episodes[16];
  EXPECT_EQ(plain.label, "peacock");  // the label defaults to the name
  EXPECT_EQ(plain.variant, "");
  EXPECT_EQ(plain.params_yaml, "{}");
  EXPECT_EQ(plain.id, "wall_test__peacock__kinematic__seed5");
  const std::vector<std::string> args = first.runArgs();
  const std::vector<std::string> expected = {"--scenario",
                                             first.scenario_file,
                                             "--planner",
                                             "peacock",
                                             "--planner-params-yaml",
                                             first.params_yaml,
                                             "--mode",
                                             "kinematic",
                                             "--seed",
                                             "5",
                                             "--time-limit",
                                             "20",
                                             "--start-jitter",
                                             "0.5",
                                             "--yaw-jitter",
                                             "10",
                                             "--camera-noise",
                                             "0.01"};
  EXPECT_EQ(args, expected);
  EXPECT_TRUE(std::filesystem::path(first.scenario_file).is_absolute());
}

TEST_F(SuiteFileTest, SpecHashesDifferPerEpisodeAndAreStable) {
  const SuiteFile a = loadSuiteFile(write(kGood));
  const SuiteFile b = loadSuiteFile(write(kGood));
  std::set<std::string> hashes;
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].spec_hash, b.episodes[i].spec_hash);
    hashes.insert(a.episodes[i].spec_hash);
  }
  EXPECT_EQ(hashes.size(), a.episodes.size());
  std::string changed = kGood;
  changed.replace(changed.find("time_limit: 20"), 14, "time_limit: 21");
  EXPECT_NE(loadSuiteFile(write(changed)).episodes[0].spec_hash, a.episodes[0].spec_hash);
}

TEST_F(SuiteFileTest, ASeedCountMeansSeedsFromZero) {
  const SuiteFile suite = loadSuiteFile(
      write("name: n\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\nmodes: [dynamic]\n"
            "seeds: 3\n"));
  ASSERT_EQ(suite.episodes.size(), 3u);
  EXPECT_EQ(suite.episodes[2].seed, 2u);
  EXPECT_EQ(suite.episodes[0].mode, "dynamic");
}

TEST_F(SuiteFileTest, BadFilesNameTheKey) {
  const std::string head = "name: n\nscenarios: [scenario.yaml]\n";
  const std::string planners = "planners: [{name: peacock}]\n";
  EXPECT_EQ(loadError(head + planners + "seeds: 2\ncolour: red\n").field(), "colour");
  EXPECT_EQ(loadError(head + "planners: []\nseeds: 2\n").field(), "planners");
  EXPECT_EQ(loadError(head + "planners: [{name: nope}]\nseeds: 2\n").field(), "planners[0].name");
  EXPECT_EQ(loadError(head + "planners: [{name: peacock}, {name: peacock}]\nseeds: 2\n").field(),
            "planners[1].label");
  EXPECT_EQ(loadError(head + "planners: [{name: peacock, lable: x}]\nseeds: 2\n").field(),
            "planners[0].lable");
  EXPECT_EQ(loadError(head + planners + "seeds: 0\n").field(), "seeds");
  EXPECT_EQ(loadError(head + planners + "seeds: -3\n").field(), "seeds");
  EXPECT_EQ(loadError(head + planners + "seeds: [1, 1]\n").field(), "seeds");
  EXPECT_EQ(loadError(head + planners).field(), "seeds");
  EXPECT_EQ(loadError(head + planners + "seeds: 1\nmodes: [fast]\n").field(), "modes");
  EXPECT_EQ(loadError(head + planners + "seeds: 1\ntime_limit: 0\n").field(), "time_limit");
  EXPECT_EQ(loadError(head + planners + "seeds: 1\nstart_jitter: {position: 1}\n").field(),
            "start_jitter.yaw_deg");
  EXPECT_EQ(loadError(head + planners + "seeds: 1\nepisode_wall_limit_s: -1\n").field(),
            "episode_wall_limit_s");
  const env::InputError missing =
      loadError("name: n\nscenarios: [missing.yaml]\n" + planners + "seeds: 1\n");
  EXPECT_EQ(missing.field(), "scenarios");
  EXPECT_NE(missing.message().find("missing.yaml"), std::string::npos) << missing.what();
  EXPECT_EQ(loadError(head + planners + "seeds: 1\nname2: x\n").file(),
            (scenario_.dir() / "suite.yaml").string());
}

// Issue 14: a huge seed count or grid was expanded before anything checked its size.
TEST_F(SuiteFileTest, SeedCountsAndGridSizesAreBounded) {
  const std::string head = "name: n\nscenarios: [scenario.yaml]\n";
  const std::string planners = "planners: [{name: peacock}]\n";
  const env::InputError seeds = loadError(head + planners + "seeds: 2147483647\n");
  EXPECT_EQ(seeds.field(), "seeds");
  EXPECT_NE(seeds.message().find("at most 100000"), std::string::npos) << seeds.what();
  std::string list = "seeds: [";
  for (int i = 0; i < 100; ++i) list += std::to_string(i) + ", ";
  list += "99999999999999999999]\n";  // beyond 64 bits
  EXPECT_EQ(loadError(head + planners + list).field(), "seeds");
  std::string grid = "planners: [{name: peacock, params: {speed: [";
  for (int i = 0; i < 400; ++i) grid += (i ? ", " : "") + std::to_string(1.0 + 0.001 * i);
  grid += "], period: [";
  for (int i = 0; i < 400; ++i) grid += (i ? ", " : "") + std::to_string(0.5 + 0.001 * i);
  grid += "]}}]\n";
  const env::InputError big = loadError(head + grid + "seeds: 1\n");
  EXPECT_EQ(big.field(), "planners");
  EXPECT_NE(big.message().find("episodes"), std::string::npos) << big.what();
}

TEST_F(SuiteFileTest, CheckSuiteRefusesABadParameterOrStartBeforeAnyEpisode) {
  const std::string head = "name: n\nscenarios: [scenario.yaml]\nseeds: 4\nmodes: [kinematic]\n";
  const SuiteFile bad_param =
      loadSuiteFile(write(head + "planners: [{name: peacock, params: {sped: 3}}]\n"));
  try {
    checkSuite(bad_param);
    ADD_FAILURE() << "accepted an unknown parameter";
  } catch (const env::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sped"), std::string::npos) << e.what();
  }
  const SuiteFile bad_value =
      loadSuiteFile(write(head + "planners: [{name: peacock, params: {speed: [3, -1]}}]\n"));
  EXPECT_THROW(checkSuite(bad_value), env::InputError);
  // the wall is at x = 9.6; starts within 12 m of the pad reach it
  const SuiteFile bad_start = loadSuiteFile(
      write(head + "planners: [{name: peacock}]\nstart_jitter: {position: 12, yaw_deg: 0}\n"));
  EXPECT_THROW(checkSuite(bad_start), env::InputError);
  EXPECT_NO_THROW(checkSuite(loadSuiteFile(write(head + "planners: [{name: peacock}]\n"))));
}

TEST(SuiteFileHash, IsFnv1a) {
  EXPECT_EQ(fnv1aHex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1aHex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace peacock::bench

namespace peacock::bench {
namespace {

TEST(SuiteFile, ALargeSuiteNeedsTheLargeFlag) {
  SuiteFile suite;
  suite.file = "big.yaml";
  suite.episodes.resize(kLargeSuiteEpisodes);
  EXPECT_NO_THROW(requireSizeAllowed(suite, false));
  suite.episodes.resize(kLargeSuiteEpisodes + 1);
  EXPECT_THROW(requireSizeAllowed(suite, false), env::InputError);
  EXPECT_NO_THROW(requireSizeAllowed(suite, true));
}

}  // namespace
}  // namespace peacock::bench
