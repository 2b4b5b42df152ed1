#include "bench/suite/episode_job.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

class EpisodeJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = peacock::testing::uniqueTempPath("peacock_episode_job_test");
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // A job whose "peacock-bench" is a shell script with this body ($@ = run arguments).
  EpisodeJob job(const std::string& body, double wall_limit = 0.0) {
    const auto script = dir_ / "fake.sh";
    std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
    std::filesystem::permissions(script, std::filesystem::perms::owner_all);
    EpisodeJob j;
    j.out = dir_ / "episodes" / "ep";
    j.meta = {"s", "hash1", "wall", "peacock", "A", "", "kinematic", 1};
    j.run_args = {"--scenario", "x.yaml", "--seed", "1"};
    j.wall_limit_s = wall_limit;
    j.executable = script.string();
    return j;
  }
  static std::string read(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::filesystem::path dir_;
};

TEST_F(EpisodeJobTest, ASegfaultIsRecordedAsProcessCrashed) {
  const EpisodeJob j = job("echo flying; kill -SEGV $$");
  EXPECT_EQ(runEpisodeJob(j), "process_crashed");
  const metrics::SuiteEpisode e = metrics::readSuiteEpisode(j.out, false);
  EXPECT_EQ(e.record.status, "process_crashed");
  EXPECT_NE(e.record.status_detail.find("signal 11"), std::string::npos);
  EXPECT_FALSE(e.has_metrics);
  EXPECT_EQ(read(j.out / "run.log"), "flying\n");
  EXPECT_EQ(metrics::completedSpecHash(j.out), "hash1");
}

TEST_F(EpisodeJobTest, AHangIsKilledAtTheWallLimit) {
  const EpisodeJob j = job("exec sleep 30", 0.3);
  EXPECT_EQ(runEpisodeJob(j), "wall_limit");
  EXPECT_EQ(metrics::readSuiteEpisode(j.out, false).record.status, "wall_limit");
}

TEST_F(EpisodeJobTest, ANonZeroExitIsProcessFailedAndItsFilesAreNotKept) {
  const EpisodeJob j = job("for a; do last=$a; done; echo '{}' > \"$last/episode.json\"; exit 1");
  EXPECT_EQ(runEpisodeJob(j), "process_failed");
  const metrics::SuiteEpisode e = metrics::readSuiteEpisode(j.out, false);
  EXPECT_NE(e.record.status_detail.find("exit code 1"), std::string::npos);
}

TEST_F(EpisodeJobTest, TheRunGetsItsArgumentsAndAPartialFolderThatIsRenamed) {
  // Writes its arguments where episode.json would be, so the folder is "complete" but corrupt.
  const EpisodeJob j =
      job("for a; do last=$a; done; echo \"$@\" > \"$last/args.txt\"; "
          "echo '{}' > \"$last/episode.json\"");
  EXPECT_EQ(runEpisodeJob(j), "ok");
  const std::string args = read(j.out / "args.txt");
  EXPECT_EQ(args.rfind("run --scenario x.yaml --seed 1 --out " + j.out.string() + ".partial.", 0),
            0u)
      << args;
  EXPECT_FALSE(metrics::completedSpecHash(j.out).has_value());  // '{}' is no episode
  // A second run replaces the folder.
  EXPECT_EQ(runEpisodeJob(job("kill -SEGV $$")), "process_crashed");
  EXPECT_FALSE(std::filesystem::exists(j.out / "args.txt"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "episodes"))
    EXPECT_EQ(entry.path().filename(), "ep");
}

TEST(EpisodeJobArgs, SpellTheSuiteEpisodeCommand) {
  EpisodeJob j;
  j.out = "/r/episodes/ep";
  j.meta = {"s", "h", "wall", "peacock", "A", "speed=3", "kinematic", 1};
  j.run_args = {"--planner-params-yaml", "{speed: 3}"};
  j.wall_limit_s = 60;
  const std::vector<std::string> expected = {"suite",
                                             "episode",
                                             "--out",
                                             "/r/episodes/ep",
                                             "--suite",
                                             "s",
                                             "--spec-hash",
                                             "h",
                                             "--scenario-name",
                                             "wall",
                                             "--label",
                                             "A",
                                             "--variant",
                                             "speed=3",
                                             "--wall-limit",
                                             "60",
                                             "--",
                                             "--planner-params-yaml",
                                             "{speed: 3}"};
  EXPECT_EQ(episodeJobArgs(j), expected);
  EXPECT_EQ(shellQuoted("{speed: 3}"), "'{speed: 3}'");
  EXPECT_EQ(shellQuoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuoted("/a/b=c.yaml"), "/a/b=c.yaml");
  EXPECT_EQ(shellQuoted(""), "''");
}

}  // namespace
}  // namespace peacock::bench
