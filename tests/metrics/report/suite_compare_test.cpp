#include "metrics/report/suite_compare.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "env/core/input_error.hpp"
#include "tests/metrics/suite_test_episodes.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::metrics {
namespace {

using testing::crashedProcess;
using testing::episode;

class SuiteCompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = peacock::testing::uniqueTempPath("peacock_baseline", ".json");
    std::ofstream(file_) << baselineJson(base_,
                                         BuildInfo{"abc", "gcc", "Release", "", currentHostInfo()});
  }
  void TearDown() override { std::filesystem::remove(file_); }
  std::vector<SuiteEpisode> base_ = {episode("A", 0, "goal_reached", 10, 100),
                                     episode("A", 1, "time_limit", 60, 300),
                                     crashedProcess("A", 2)};
  std::filesystem::path file_;
};

TEST_F(SuiteCompareTest, AnUnchangedRunPasses) {
  const BaselineComparison c = compareToBaseline(base_, file_);
  EXPECT_EQ(c.regressions, 0u) << c.report;
  EXPECT_EQ(c.compared, 3u);
  EXPECT_EQ(c.identical_maps, 2u);
  EXPECT_NE(c.report.find("Nothing moved."), std::string::npos);
}

TEST_F(SuiteCompareTest, ExactFailsOnAnyChangeAndOnAMapHashTheDefaultOnlyReports) {
  std::vector<SuiteEpisode> now = base_;
  now[0].record.table3.duration_s += 0.001;  // far within tolerance
  now[1].record.map_hash += 1;
  const BaselineComparison tolerant = compareToBaseline(now, file_);
  EXPECT_EQ(tolerant.regressions, 0u) << tolerant.report;
  EXPECT_NE(tolerant.report.find("| A_kinematic_1 | map_hash |"), std::string::npos);
  EXPECT_NE(tolerant.report.find("| information |"), std::string::npos) << tolerant.report;
  const BaselineComparison exact = compareToBaseline(now, file_, true);
  EXPECT_EQ(exact.regressions, 2u) << exact.report;
  EXPECT_EQ(compareToBaseline(base_, file_, true).regressions, 0u);
}

TEST_F(SuiteCompareTest, TheFirstLineNamesTheHostsAndSaysWhenTheyDiffer) {
  const BaselineComparison same = compareToBaseline(base_, file_);
  EXPECT_EQ(same.report.rfind("Host: the same as the baseline's", 0), 0u) << same.report;
  const BuildInfo other{"abc", "gcc", "Release", "",
                        HostInfo{"Other CPU", "x86-64-v3", "auto", "", currentHostInfo().libm}};
  std::ofstream(file_) << baselineJson(base_, other);
  const BaselineComparison different = compareToBaseline(base_, file_);
  EXPECT_EQ(different.report.rfind("Host: DIFFERENT from the baseline's", 0), 0u)
      << different.report;
  EXPECT_NE(different.report.find("Other CPU, x86-64-v3"), std::string::npos);
  EXPECT_EQ(different.regressions, 0u);
}

// Issue 27: another suite's episodes against this baseline printed rows of REGRESSION with no
// hint why; the report now says so first (and a baseline without a suite name, as written
// before, compares as it did).
TEST_F(SuiteCompareTest, AnotherSuitesEpisodesAreNamedFirst) {
  std::vector<SuiteEpisode> other = base_;
  for (SuiteEpisode& e : other) e.meta.suite = "paper";
  const BaselineComparison c = compareToBaseline(other, file_);
  EXPECT_EQ(c.report.rfind("**Different suites**: the baseline was written from suite 'test', "
                           "these episodes are of suite 'paper'",
                           0),
            0u)
      << c.report;
  EXPECT_EQ(c.regressions, 1u);
  std::ifstream in(file_);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::size_t at = text.find("\"suite\": \"test\",");
  ASSERT_NE(at, std::string::npos) << text;
  text.erase(at, std::string("\"suite\": \"test\",").size());
  std::ofstream(file_) << text;
  EXPECT_EQ(compareToBaseline(other, file_).regressions, 0u);
}

TEST_F(SuiteCompareTest, AChangedStatusOrAMetricBeyondToleranceFails) {
  std::vector<SuiteEpisode> now = base_;
  now[0].record.status = "crashed";
  now[1].record.table3.mapped_volume_m3 = 150.0;  // halved
  now[1].record.coverage *= 1.001;                // within 0.01 of coverage
  const BaselineComparison c = compareToBaseline(now, file_);
  EXPECT_EQ(c.regressions, 2u) << c.report;
  EXPECT_NE(c.report.find("| A_kinematic_0 | status | goal_reached | crashed |  | REGRESSION |"),
            std::string::npos)
      << c.report;
  EXPECT_NE(c.report.find("| A_kinematic_1 | mapped_volume_m3 | 300 | 150 | -50% | REGRESSION |"),
            std::string::npos);
  EXPECT_NE(c.report.find("| A_kinematic_1 | coverage | 0.3 | 0.3003 | +0.1% | within tolerance |"),
            std::string::npos);
}

TEST_F(SuiteCompareTest, ChangesWithinTheAbsoluteFloorPassAndBeyondBothFail) {
  std::vector<SuiteEpisode> now = base_;
  now[0].record.table3.duration_s += 0.4;       // 4 %, but within 0.5 s
  now[1].record.table3.flight_length_m += 3.0;  // 2.5 % of 120 m and over 1 m
  const BaselineComparison c = compareToBaseline(now, file_);
  EXPECT_EQ(c.regressions, 1u) << c.report;
  EXPECT_NE(c.report.find("| A_kinematic_0 | duration_s | 10 | 10.4 | +4% | within tolerance |"),
            std::string::npos)
      << c.report;
  EXPECT_NE(c.report.find("| A_kinematic_1 | flight_length_m | 120 | 123 | +2.5% | REGRESSION |"),
            std::string::npos)
      << c.report;
}

TEST_F(SuiteCompareTest, TheReferenceTimeVolumeIsNullUntilReachedAndAChangeThereFails) {
  // Neither episode in base_ reached the reference time: null both sides compares equal.
  std::vector<SuiteEpisode> now = base_;
  EXPECT_EQ(compareToBaseline(now, file_).regressions, 0u);
  EXPECT_NE(std::ifstream(file_).peek(), EOF);
  now[1].record.reference_time_reached = true;
  now[1].record.mapped_volume_at_reference_time_m3 = 250.0;
  const BaselineComparison c = compareToBaseline(now, file_);
  EXPECT_EQ(c.regressions, 1u) << c.report;
  EXPECT_NE(c.report.find("| A_kinematic_1 | mapped_volume_at_reference_time_m3 | null | 250 |"),
            std::string::npos)
      << c.report;
}

TEST_F(SuiteCompareTest, AMissingOrNewEpisodeFails) {
  std::vector<SuiteEpisode> now = {base_[0], base_[1], episode("B", 0, "goal_reached", 1, 1)};
  const BaselineComparison c = compareToBaseline(now, file_);
  EXPECT_EQ(c.regressions, 2u) << c.report;
  EXPECT_NE(c.report.find("| A_crash_2 | episode | process_crashed | missing |"),
            std::string::npos);
  EXPECT_NE(c.report.find("| B_kinematic_0 | episode | not in the baseline |"), std::string::npos);
}

TEST_F(SuiteCompareTest, ABadBaselineIsAnInputError) {
  std::ofstream(file_) << "{\"schema\": \"peacock-bench/baseline/1\", \"episodes\": [{\"id\": ";
  EXPECT_THROW(compareToBaseline(base_, file_), env::InputError);
  std::filesystem::remove(file_);
  EXPECT_THROW(compareToBaseline(base_, file_), env::InputError);
}

}  // namespace
}  // namespace peacock::metrics
