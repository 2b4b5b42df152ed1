#include "bench/suite/suite_runner.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "tests/skip_unless_ci.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "bench/suite/child_process.hpp"
#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::TempScenario;

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs a shell command; its exit status (-1 when it did not exit normally).
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kExe = PEACOCK_BENCH_EXE;

// The cell of column in the table.csv line that starts with prefix.
std::string csvCell(const std::string& csv, const std::string& prefix, const std::string& column) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(field);
    return fields;
  };
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = split(line);
  while (std::getline(lines, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    const std::vector<std::string> row = split(line);
    for (std::size_t i = 0; i < header.size() && i < row.size(); ++i)
      if (header[i] == column) return row[i];
  }
  return "<none>";
}

// Short episodes on the one-wall world: two planner variants, one mode, three seeds.
class SuiteRunnerTest : public ::testing::Test {
 protected:
  std::filesystem::path suiteFile(const std::string& name = "small",
                                  const std::string& extra = "") {
    const auto file = scenario_.dir() / (name + ".yaml");
    std::ofstream(file) << "name: " << name << "\nscenarios: [scenario.yaml]\n"
                        << "planners:\n  - {name: peacock}\n"
                        << "  - {name: peacock, label: slow, params: {speed: [2, 3]}}\n"
                        << "modes: [kinematic]\nseeds: 2\n"
                        << "start_jitter: {position: 0.3, yaw_deg: 5}\ntime_limit: 1.5\n"
                        << extra;
    return file;
  }
  std::filesystem::path dir(const std::string& name) const { return scenario_.dir() / name; }
  std::string run(const std::filesystem::path& file, const std::filesystem::path& out,
                  const std::string& options = "-j 2") {
    return kExe + " suite run " + file.string() + " --out " + out.string() + " " + options + " >" +
           (out.string() + ".out") + " 2>" + (out.string() + ".err");
  }
  static void expectSameTables(const std::filesystem::path& a, const std::filesystem::path& b) {
    for (const char* table : {"table.md", "table.csv"}) {
      const std::string text = readText(a / table);
      EXPECT_FALSE(text.empty()) << (a / table);
      EXPECT_EQ(text, readText(b / table)) << table;
    }
  }
  TempScenario scenario_;
};

TEST_F(SuiteRunnerTest, RunWritesEveryEpisodeAndTheReport) {
  ASSERT_EQ(shell(run(suiteFile(), dir("a"))), 0) << readText(dir("a").string() + ".err");
  const std::string table = readText(dir("a") / "table.md");
  EXPECT_NE(table.find("| wall_test | peacock | - | kinematic | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| wall_test | slow | speed=2 | kinematic | 2 |"), std::string::npos);
  EXPECT_NE(table.find("| wall_test | slow | speed=3 | kinematic | 2 |"), std::string::npos);
  EXPECT_NE(table.find("## Pairwise"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir("a") / "ompl_benchmark.wall_test.kinematic.log"));
  EXPECT_TRUE(std::filesystem::exists(dir("a") / "timing.md"));
  EXPECT_TRUE(std::filesystem::exists(dir("a") / "episodes" /
                                      "wall_test__slow__speed=3__kinematic__seed1" / "map.bt"));
  const std::string err = readText(dir("a").string() + ".err");
  EXPECT_NE(err.find("suite: 6/6 done, 0 failed"), std::string::npos) << err;
  EXPECT_EQ(err.find("done.\n"), std::string::npos) << err;  // no OctoMap chatter

  // A rerun skips everything and gives the same tables.
  const std::string first = readText(dir("a") / "table.md");
  ASSERT_EQ(shell(run(suiteFile(), dir("a"))), 0);
  EXPECT_NE(readText(dir("a").string() + ".err").find("6 of 6 episodes already complete"),
            std::string::npos);
  EXPECT_EQ(readText(dir("a") / "table.md"), first);

  // The regression baseline of this run, then compare: unchanged passes, a changed status fails,
  // a missing baseline is bad input.
  const std::string baseline = dir("a").string() + ".baseline.json";
  ASSERT_EQ(
      shell(kExe + " suite baseline " + dir("a").string() + " --out " + baseline + " >/dev/null"),
      0);
  EXPECT_EQ(shell(kExe + " suite compare " + dir("a").string() + " " + baseline + " >/dev/null"),
            0);
  const auto record =
      dir("a") / "episodes" / "wall_test__peacock__kinematic__seed0" / "episode.json";
  std::string text = readText(record);
  // Another valid status (an unknown one is a corrupt file: exit 2, issue 27).
  const std::size_t value = text.find("\"status\": \"") + 11;
  text.replace(value, text.find('"', value) - value, "diverged");
  std::ofstream(record) << text;
  EXPECT_EQ(shell(kExe + " suite compare " + dir("a").string() + " " + baseline + " >/dev/null"),
            1);
  EXPECT_EQ(shell(kExe + " suite compare " + dir("a").string() + " /nonexistent.json 2>/dev/null"),
            2);
}

TEST_F(SuiteRunnerTest, PlanLinesUnderGnuParallelGiveTheSameTablesAsRun) {
  if (shell("command -v parallel >/dev/null") != 0)
    PEACOCK_SKIP_UNLESS_CI("GNU parallel not installed");
  ASSERT_EQ(shell(run(suiteFile(), dir("run"))), 0);
  const std::string plan = dir("plan").string() + ".txt";
  ASSERT_EQ(shell(kExe + " suite plan " + suiteFile().string() + " --out " + dir("plan").string() +
                  " >" + plan),
            0);
  std::istringstream lines(readText(plan));
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind(kExe + " suite episode --out ", 0), 0u) << line;
    ++count;
  }
  EXPECT_EQ(count, 6);
  ASSERT_EQ(shell("parallel -j 2 --will-cite < " + plan + " 2>/dev/null"), 0);
  ASSERT_EQ(shell(kExe + " suite report " + dir("plan").string() + " >/dev/null"), 0);
  expectSameTables(dir("run"), dir("plan"));
  // The plan lines are idempotent: running them again changes nothing.
  ASSERT_EQ(shell("parallel -j 2 --will-cite < " + plan + " 2>/dev/null"), 0);
  ASSERT_EQ(shell(kExe + " suite report " + dir("plan").string() + " >/dev/null"), 0);
  expectSameTables(dir("run"), dir("plan"));
}

TEST_F(SuiteRunnerTest, KillNineAtSeveralPointsThenResumeGivesIdenticalTables) {
  ASSERT_EQ(shell(run(suiteFile(), dir("whole"))), 0);
  const std::vector<std::string> argv = {
      kExe, "suite", "run", suiteFile().string(), "--out", dir("killed").string(), "-j", "2"};
  // Kill points spread over the run: while checking, while the first episodes fly, later.
  for (const int ms : {150, 500, 900, 1300, 1800}) {
    const pid_t suite = startChild(argv, dir("killed").string() + ".log");
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(suite, SIGKILL);  // the suite process only: its children die with it (PDEATHSIG)
    const ChildExit exit = waitChild(suite);
    if (!exit.signaled) break;  // it had finished already
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // orphans' SIGKILL lands
  ASSERT_EQ(shell(run(suiteFile(), dir("killed"))), 0) << readText(dir("killed").string() + ".err");
  expectSameTables(dir("whole"), dir("killed"));
  for (const auto& entry : std::filesystem::directory_iterator(dir("killed") / "episodes"))
    EXPECT_EQ(entry.path().filename().string().find(".partial."), std::string::npos);
}

TEST_F(SuiteRunnerTest, ResumeRerunsPartialCorruptAndChangedEpisodesByName) {
  ASSERT_EQ(shell(run(suiteFile(), dir("r"))), 0);
  const std::string reference = readText(dir("r") / "table.md");
  const auto episodes = dir("r") / "episodes";
  std::ofstream(episodes / "wall_test__peacock__kinematic__seed0" / "episode.json") << "{\"sch";
  std::filesystem::remove(episodes / "wall_test__slow__speed=2__kinematic__seed1" /
                          "suite_episode.json");
  std::filesystem::remove_all(episodes / "wall_test__slow__speed=3__kinematic__seed0");
  std::filesystem::create_directories(episodes /
                                      "wall_test__slow__speed=3__kinematic__seed0.partial.99");
  ASSERT_EQ(shell(run(suiteFile(), dir("r"))), 0);
  const std::string err = readText(dir("r").string() + ".err");
  EXPECT_NE(err.find("rerun wall_test__peacock__kinematic__seed0: partial or corrupt"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("rerun wall_test__slow__speed=2__kinematic__seed1: partial or corrupt"),
            std::string::npos);
  EXPECT_NE(err.find("rerun wall_test__slow__speed=3__kinematic__seed0: interrupted"),
            std::string::npos);
  EXPECT_NE(err.find("3 of 6 episodes already complete"), std::string::npos);
  EXPECT_EQ(readText(dir("r") / "table.md"), reference);
  // A changed spec (another time limit) reruns everything under the same suite name.
  ASSERT_EQ(shell(run(suiteFile("small", "camera_noise: 0.0\n"), dir("r"))), 0);
  EXPECT_NE(readText(dir("r").string() + ".err").find("its spec changed"), std::string::npos);
}

TEST_F(SuiteRunnerTest, ACrashingOrHangingEpisodeIsRecordedAndTheSuiteFinishes) {
  // A wrapper in place of peacock-bench: seed 1 of 'slow speed=2' segfaults, seed 1 of
  // 'slow speed=3' hangs past the wall limit; the others run for real.
  const auto wrapper = scenario_.dir() / "faulty.sh";
  std::ofstream(wrapper) << "#!/bin/sh\n"
                         << "case \"$*\" in\n"
                         << "  *'speed: 2'*'--seed 1 '*) kill -SEGV $$ ;;\n"
                         << "  *'speed: 3'*'--seed 1 '*) exec sleep 600 ;;\n"
                         << "esac\nexec " << kExe << " \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  // The guard must outlast a real 1.5 s episode in any build (a sanitizer build under load
  // takes several wall seconds) and still end the hang long before it would.
  const auto file = suiteFile("faulty", "episode_wall_limit_s: 30\n");
  ASSERT_EQ(shell(run(file, dir("f"), "-j 2 --episode-exe " + wrapper.string())), 0)
      << readText(dir("f").string() + ".err");
  const std::string csv = readText(dir("f") / "table.csv");
  EXPECT_EQ(csvCell(csv, "wall_test,slow,speed=2,", "process_crashed"), "1") << csv;
  EXPECT_EQ(csvCell(csv, "wall_test,slow,speed=2,", "episodes"), "2");
  EXPECT_EQ(csvCell(csv, "wall_test,slow,speed=2,", "duration_s_n"), "1");  // no metrics
  EXPECT_EQ(csvCell(csv, "wall_test,slow,speed=3,", "wall_limit"), "1");
  EXPECT_EQ(csvCell(csv, "wall_test,peacock,,", "process_crashed"), "0");
  const std::string crashed = readText(
      dir("f") / "episodes" / "wall_test__slow__speed=2__kinematic__seed1" / "episode.json");
  EXPECT_NE(crashed.find("\"status\": \"process_crashed\""), std::string::npos) << crashed;
  EXPECT_NE(crashed.find("signal 11"), std::string::npos);
  const std::string err = readText(dir("f").string() + ".err");
  EXPECT_NE(err.find("failed wall_test__slow__speed=3__kinematic__seed1: wall_limit"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("6/6 done, 2 failed"), std::string::npos);
  // A failure is a result: a rerun does not repeat it.
  ASSERT_EQ(shell(run(file, dir("f"), "-j 2 --episode-exe " + wrapper.string())), 0);
  EXPECT_NE(readText(dir("f").string() + ".err").find("6 of 6 episodes already complete"),
            std::string::npos);
}

// Issue 27 item 9: two or three `suite run`s on one folder deleted each other's episodes in
// progress and ran every episode 2-3 times. The second is refused, naming the first.
TEST_F(SuiteRunnerTest, ASecondRunOnTheSameFolderIsRefusedWhileTheFirstRuns) {
  const auto wrapper = scenario_.dir() / "hang_lock.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nexec sleep 61.567\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const pid_t first = startChild({kExe, "suite", "run", suiteFile().string(), "--out",
                                  dir("l").string(), "--episode-exe", wrapper.string()},
                                 dir("l").string() + ".log");
  for (int i = 0; i < 300 && !std::filesystem::exists(dir("l") / "suite_name.txt"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(shell(run(suiteFile(), dir("l"))), 2);
  const std::string err = readText(dir("l").string() + ".err");
  EXPECT_NE(err.find("is in use by pid " + std::to_string(first)), std::string::npos) << err;
  EXPECT_EQ(shell(kExe + " suite report " + dir("l").string() + " >/dev/null 2>&1"), 2);
  kill(first, SIGINT);
  EXPECT_EQ(waitChild(first).exit_code, 130);
  EXPECT_FALSE(std::filesystem::exists(dir("l") / "suite.lock"));
}

// Issue 27 item 18: array task id 0 gave a raw sed error.
TEST(SlurmScript, RunsItsLineAndRefusesATaskIdThatIsNoLine) {
  const std::filesystem::path plan = std::filesystem::temp_directory_path() /
                                     ("peacock_plan_" + std::to_string(getpid()) + ".txt");
  std::ofstream(plan) << "echo first\necho second\n";
  const std::string script = PEACOCK_SOURCE_DIR "/scripts/slurm_suite.sbatch";
  const auto task = [&](const std::string& id, const std::string& out) {
    return shell("SLURM_ARRAY_TASK_ID=" + id + " bash " + script + " " + plan.string() + " >" +
                 out + " 2>&1");
  };
  const std::string out = plan.string() + ".out";
  EXPECT_EQ(task("2", out), 0);
  EXPECT_EQ(readText(out), "second\n");
  for (const char* bad : {"0", "3", "x"}) {
    EXPECT_EQ(task(bad, out), 2) << bad;
    EXPECT_NE(readText(out).find("is not a line of"), std::string::npos) << readText(out);
  }
  std::filesystem::remove(plan);
  std::filesystem::remove(out);
}

TEST_F(SuiteRunnerTest, SigintKillsTheEpisodesAndTheSameCommandResumes) {
  // Episodes that hang until killed: SIGINT must end them, not wait for them.
  const auto wrapper = scenario_.dir() / "hang.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nexec sleep 61.234\n";  // a duration to find it by
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const pid_t suite = startChild({kExe, "suite", "run", suiteFile().string(), "--out",
                                  dir("i").string(), "-j", "2", "--episode-exe", wrapper.string()},
                                 dir("i").string() + ".log");
  // Wait until both episodes are running (their partial folders exist).
  for (int i = 0; i < 300; ++i) {
    int partial = 0;
    if (std::filesystem::exists(dir("i") / "episodes"))
      for (const auto& entry : std::filesystem::directory_iterator(dir("i") / "episodes"))
        partial += entry.path().string().find(".partial.") != std::string::npos ? 1 : 0;
    if (partial == 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(suite, SIGINT);
  const ChildExit exit = waitChild(suite);
  EXPECT_FALSE(exit.signaled);
  EXPECT_EQ(exit.exit_code, 130);
  EXPECT_NE(readText(dir("i").string() + ".log").find("interrupted; rerun the same command"),
            std::string::npos);
  EXPECT_EQ(shell("pgrep -fx 'sleep 61.234' >/dev/null"), 1) << "an episode survived";
  ASSERT_EQ(shell(run(suiteFile(), dir("i"))), 0);
  EXPECT_NE(readText(dir("i").string() + ".err").find("interrupted while being written"),
            std::string::npos);
}

TEST_F(SuiteRunnerTest, AFolderOfAnotherSuiteIsRefusedUnlessOverwrite) {
  ASSERT_EQ(shell(run(suiteFile("one"), dir("d"))), 0);
  EXPECT_EQ(shell(run(suiteFile("two"), dir("d"))), 2);
  EXPECT_NE(readText(dir("d").string() + ".err").find("holds results of suite 'one'"),
            std::string::npos);
  ASSERT_EQ(shell(run(suiteFile("two"), dir("d"), "-j 2 --overwrite")), 0);
  EXPECT_EQ(readText(dir("d") / "suite_name.txt"), "two\n");
}

// Issue 27 item 4: `--overwrite` deleted everything in --out, the suite file inside it and a
// user's notes too (the recorded suite.yaml was then 0 bytes). Only a suite's own files go.
TEST_F(SuiteRunnerTest, OverwriteRemovesOnlyWhatASuiteWroteAndNeverTheSuiteFile) {
  ASSERT_EQ(shell(run(suiteFile("one"), dir("o"))), 0);
  std::ofstream(dir("o") / "notes.txt") << "mine\n";
  const auto inside = dir("o") / "my_suite.yaml";
  std::ofstream(inside) << "name: two\nscenarios: [" << (scenario_.dir() / "scenario.yaml").string()
                        << "]\nplanners: [{name: peacock}]\nmodes: [kinematic]\nseeds: 1\n";
  const std::string suite_text = readText(inside);
  ASSERT_EQ(shell(kExe + " suite plan " + inside.string() + " --out " + dir("o").string() +
                  " --overwrite >" + dir("o").string() + ".plan 2>&1"),
            0)
      << readText(dir("o").string() + ".plan");
  EXPECT_EQ(readText(dir("o") / "notes.txt"), "mine\n");
  EXPECT_EQ(readText(inside), suite_text);
  EXPECT_EQ(readText(dir("o") / "suite.yaml"), suite_text);
  EXPECT_EQ(readText(dir("o") / "suite_name.txt"), "two\n");
  EXPECT_FALSE(std::filesystem::exists(dir("o") / "table.md"));  // suite one's report went
  EXPECT_TRUE(std::filesystem::is_empty(dir("o") / "episodes"));

  // A folder without a suite's marker that holds other files is refused even with
  // --overwrite, and nothing in it is touched.
  std::filesystem::create_directories(dir("mine"));
  std::ofstream(dir("mine") / "thesis.tex") << "x\n";
  EXPECT_EQ(shell(run(suiteFile("one"), dir("mine"), "--overwrite")), 2);
  EXPECT_NE(readText(dir("mine").string() + ".err").find("holds files no suite wrote (thesis.tex)"),
            std::string::npos)
      << readText(dir("mine").string() + ".err");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir("mine")),
                          std::filesystem::directory_iterator()),
            1);
  // A file where the folder goes.
  std::ofstream(dir("file")) << "x\n";
  EXPECT_EQ(shell(run(suiteFile("one"), dir("file"))), 2);
  EXPECT_NE(readText(dir("file").string() + ".err").find("exists and is not a folder"),
            std::string::npos);
}

// Issue 27 item 8: after a suite was edited down (same name), the report still listed the
// earlier episodes and kept their OMPL logs.
TEST_F(SuiteRunnerTest, TheReportCoversOnlyTheSuitesCurrentEpisodes) {
  const auto two_modes = scenario_.dir() / "edit.yaml";
  std::ofstream(two_modes)
      << "name: edit\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
      << "modes: [kinematic, dynamic]\nseeds: 2\ntime_limit: 1.5\n";
  ASSERT_EQ(shell(run(two_modes, dir("e"))), 0);
  EXPECT_TRUE(std::filesystem::exists(dir("e") / "ompl_benchmark.wall_test.dynamic.log"));
  std::ofstream(two_modes)
      << "name: edit\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
      << "modes: [kinematic]\nseeds: [0]\ntime_limit: 1.5\n";
  ASSERT_EQ(shell(run(two_modes, dir("e"))), 0);
  const std::string table = readText(dir("e") / "table.md");
  EXPECT_NE(table.find("1 episodes"), std::string::npos) << table;
  EXPECT_EQ(table.find("dynamic"), std::string::npos) << table;
  EXPECT_FALSE(std::filesystem::exists(dir("e") / "ompl_benchmark.wall_test.dynamic.log"));
  EXPECT_NE(readText(dir("e").string() + ".err")
                .find("left out 3 episode folder(s) the suite no longer has"),
            std::string::npos)
      << readText(dir("e").string() + ".err");
  // `suite report` on its own reads the same list.
  ASSERT_EQ(shell(kExe + " suite report " + dir("e").string() + " >/dev/null 2>" +
                  dir("e").string() + ".report"),
            0);
  EXPECT_EQ(readText(dir("e") / "table.md"), table);
}

// Issue 11's check end to end on real episodes: a baseline of Peacock in the held-short
// corridor, an unchanged rerun passes, and a deliberately broken Peacock (its safety checks
// off) under the same label fails the compare.
TEST_F(SuiteRunnerTest, CompareFailsOnADeliberatelyBrokenPlannerAndPassesAnUnchangedRerun) {
  const auto suite = [&](const std::string& file, const std::string& params) {
    const auto path = scenario_.dir() / file;
    std::ofstream(path) << "name: corridor\nscenarios: [" << PEACOCK_SOURCE_DIR
                        << "/env/scenarios/l_corridor.yaml]\nplanners:\n"
                        << "  - {name: peacock, label: peacock, params: {" << params << "}}\n"
                        << "modes: [kinematic]\nseeds: [0]\n";
    return path;
  };
  const auto good = suite("good.yaml", "");
  ASSERT_EQ(shell(run(good, dir("good"))), 0);
  ASSERT_EQ(shell(run(good, dir("rerun"), "-j 2 --overwrite")), 0);
  const auto broken = suite("broken.yaml",
                            "safety_check: false, unknown_first_step_blocks: false, "
                            "unknown_in_safety_ball_blocks: false, stopping_path_check: false");
  ASSERT_EQ(shell(run(broken, dir("broken"))), 0);
  const std::string baseline = dir("good").string() + ".baseline.json";
  ASSERT_EQ(shell(kExe + " suite baseline " + dir("good").string() + " --out " + baseline +
                  " >/dev/null"),
            0);
  EXPECT_EQ(shell(kExe + " suite compare " + dir("rerun").string() + " " + baseline + " >" +
                  dir("rerun").string() + ".compare"),
            0);
  EXPECT_NE(readText(dir("rerun").string() + ".compare").find("Nothing moved."), std::string::npos);
  EXPECT_EQ(shell(kExe + " suite compare " + dir("broken").string() + " " + baseline + " >" +
                  dir("broken").string() + ".compare"),
            1);
  const std::string report = readText(dir("broken").string() + ".compare");
  // The broken planner's episode moves: a metric row, or (it crashes) its status.
  EXPECT_TRUE(report.find("| duration_s |") != std::string::npos ||
              report.find("| status |") != std::string::npos)
      << report;
  EXPECT_NE(report.find("REGRESSION"), std::string::npos) << report;
}

}  // namespace
}  // namespace peacock::bench
