#include "bench/sim/plan_snapshot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

class PlanSnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = peacock::testing::uniqueTempPath("peacock_plan_snapshot_test");
    env::OccupancyMap map{env::MapParams{}};
    env::ScanFrame frame;
    frame.origin = {0.25, 0.25, 2.25};
    frame.hits = {{5.25, 0.25, 2.25}, {5.25, 1.25, 2.25}};
    frame.free_ray_ends = {{0.25, 20.25, 2.25}};
    map.insert(frame);
    snapshot_.time_s = 12.3456789;
    snapshot_.state.position = {1.0 / 3.0, -2.5, 2.25};
    snapshot_.state.velocity = {4.9, 0.1, 0.0};
    snapshot_.state.yaw = 0.1234567890123;
    snapshot_.has_reference = true;
    snapshot_.reference.position = {1.0 / 7.0, -2.4, 2.2};
    snapshot_.reference.velocity = {5.0, 0.0, 0.0};
    snapshot_.map_serialized = map.serialized();
    snapshot_.map_hash = map.hash();
    snapshot_.source = "test";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The snapshot's YAML with one line replaced (or removed when replacement is empty).
  void rewriteLine(const std::string& key, const std::string& replacement) {
    std::ifstream in(dir_ / "snapshot.yaml");
    std::stringstream out;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(key, 0) == 0) {
        if (!replacement.empty()) out << replacement << "\n";
      } else {
        out << line << "\n";
      }
    }
    in.close();
    std::ofstream(dir_ / "snapshot.yaml") << out.str();
  }

  std::string fieldOfError() {
    try {
      loadPlanSnapshot(dir_ / "snapshot.yaml");
    } catch (const env::InputError& e) {
      return e.field();
    }
    return "<no error>";
  }

  std::filesystem::path dir_;
  PlanSnapshot snapshot_;
};

TEST_F(PlanSnapshotTest, RoundTripsExactly) {
  writePlanSnapshot(dir_, snapshot_);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "snapshot.yaml.tmp"));
  const LoadedPlanSnapshot loaded = loadPlanSnapshot(dir_ / "snapshot.yaml");
  const PlanSnapshot& s = loaded.snapshot;
  EXPECT_EQ(s.time_s, snapshot_.time_s);
  EXPECT_EQ(s.state.position, snapshot_.state.position);  // bit-identical
  EXPECT_EQ(s.state.velocity, snapshot_.state.velocity);
  EXPECT_EQ(s.state.yaw, snapshot_.state.yaw);
  EXPECT_NEAR(s.state.rotation(1, 0), std::sin(snapshot_.state.yaw), 1e-15);
  EXPECT_TRUE(s.has_reference);
  EXPECT_EQ(s.reference.position, snapshot_.reference.position);
  EXPECT_EQ(s.reference.velocity, snapshot_.reference.velocity);
  EXPECT_EQ(s.source, "test");
  EXPECT_EQ(s.map_hash, snapshot_.map_hash);
  EXPECT_EQ(loaded.map.hash(), snapshot_.map_hash);
  EXPECT_EQ(s.map_params.range_model, env::RangeModel::euclidean);
}

TEST_F(PlanSnapshotTest, RangeModelRoundTrips) {
  snapshot_.map_params.range_model = env::RangeModel::depth;
  writePlanSnapshot(dir_, snapshot_);
  EXPECT_EQ(loadPlanSnapshot(dir_ / "snapshot.yaml").snapshot.map_params.range_model,
            env::RangeModel::depth);
}

TEST_F(PlanSnapshotTest, WithoutReference) {
  snapshot_.has_reference = false;
  writePlanSnapshot(dir_, snapshot_);
  EXPECT_FALSE(loadPlanSnapshot(dir_ / "snapshot.yaml").snapshot.has_reference);
}

TEST_F(PlanSnapshotTest, BadFilesAreInputErrors) {
  writePlanSnapshot(dir_, snapshot_);
  rewriteLine("map_hash:", "map_hash: 12345");  // stale map
  EXPECT_EQ(fieldOfError(), "map_hash");
  writePlanSnapshot(dir_, snapshot_);
  rewriteLine("yaw:", "");
  EXPECT_EQ(fieldOfError(), "yaw");
  writePlanSnapshot(dir_, snapshot_);
  rewriteLine("yaw:", "yaw: 0.1\nspeed: 3");
  EXPECT_EQ(fieldOfError(), "speed");  // unknown key
  writePlanSnapshot(dir_, snapshot_);
  rewriteLine("position:", "position: [1, 2]");
  EXPECT_EQ(fieldOfError(), "position");
  writePlanSnapshot(dir_, snapshot_);
  rewriteLine("map_file:", "map_file: missing.ot");
  EXPECT_NE(fieldOfError(), "<no error>");
  EXPECT_THROW(loadPlanSnapshot(dir_ / "absent.yaml"), env::InputError);
}

// Issue 14 item 3: a truncated, appended-to or bit-flipped snapshot.ot is refused naming the
// .ot file before OctoMap reads it (which trusts its input), or by the hash check after.
TEST_F(PlanSnapshotTest, ACorruptMapFileIsRefusedNamingIt) {
  const auto fileOfError = [&] {
    try {
      loadPlanSnapshot(dir_ / "snapshot.yaml");
    } catch (const env::InputError& e) {
      return e.file();
    }
    return std::string("<no error>");
  };
  const std::string ot = (dir_ / "snapshot.ot").string();
  const std::string& bytes = snapshot_.map_serialized;
  writePlanSnapshot(dir_, snapshot_);
  std::ofstream(ot, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(fileOfError(), ot);
  std::ofstream(ot, std::ios::binary | std::ios::trunc) << bytes << "tail";
  EXPECT_EQ(fileOfError(), ot);
  std::string flipped = bytes;
  flipped[flipped.size() - 6] = static_cast<char>(flipped[flipped.size() - 6] ^ 0x40);
  std::ofstream(ot, std::ios::binary | std::ios::trunc) << flipped;
  EXPECT_NE(fileOfError(), "<no error>");           // a log-odds bit: the hash no longer matches
  rewriteLine("map_file:", "map_file: /dev/zero");  // a device is never read (it never ends)
  EXPECT_EQ(fileOfError(), "/dev/zero");
}

TEST(PlanSnapshotAsset, CommittedMazeSnapshotLoads) {
  // bench/data/maze_t60 is made by scripts/make_bench_assets.sh and read by
  // BM_PeacockScoreCycle: a cruise cycle in the maze.
  const LoadedPlanSnapshot loaded = loadPlanSnapshot(std::filesystem::path(PEACOCK_SOURCE_DIR) /
                                                     "bench/data/maze_t60/snapshot.yaml");
  EXPECT_GE(loaded.snapshot.time_s, 60.0);
  EXPECT_GT(loaded.snapshot.state.velocity.head<2>().norm(), 2.5);  // cruising
  EXPECT_GT(loaded.map.nodeCount(), 10000u);
  EXPECT_LT(std::abs(loaded.snapshot.state.position.x()), 45.0);
  EXPECT_LT(std::abs(loaded.snapshot.state.position.y()), 45.0);
}

}  // namespace
}  // namespace peacock::bench
