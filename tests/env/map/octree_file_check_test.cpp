#include "env/map/octree_file_check.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/map/occupancy_map.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::env {
namespace {

std::string readBytes(const std::filesystem::path& file) {
  std::stringstream text;
  text << std::ifstream(file, std::ios::binary).rdbuf();
  return text.str();
}

// A small map with free and occupied cells, so both formats hold inner nodes and leaves.
OccupancyMap smallMap() {
  OccupancyMap map(MapParams{});
  ScanFrame frame;
  frame.origin = {0.25, 0.25, 0.25};
  frame.hits = {{3.25, 1.25, 0.75}, {2.75, -1.25, 1.25}};
  map.insert(frame);
  return map;
}

class OctreeFile : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove(file_); }
  void write(const std::string& bytes) {
    std::ofstream(file_, std::ios::binary | std::ios::trunc) << bytes;
  }
  // The field of the InputError the check throws on the file, or "no error".
  std::string refusal(OctreeFormat format) const {
    try {
      checkOctreeFile(file_, format);
      return "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file_.string());
      return e.field();
    }
  }
  std::filesystem::path file_ = peacock::testing::uniqueTempPath("peacock_octree", ".ot");
};

TEST_F(OctreeFile, WhatTheHarnessWritesPassesInBothFormats) {
  checkOctreeFile(PEACOCK_SOURCE_DIR "/bench/data/maze_t60/snapshot.ot", OctreeFormat::full);
  write(smallMap().serialized());
  EXPECT_EQ(refusal(OctreeFormat::full), "no error");
  smallMap().writeBinary(file_);
  EXPECT_EQ(refusal(OctreeFormat::binary), "no error");
  EXPECT_EQ(refusal(OctreeFormat::full), "");  // a .bt is not an .ot: the first line differs
}

TEST_F(OctreeFile, TruncatedOrAppendedNodeStreamsAreRefusedInBothFormats) {
  const std::string full = smallMap().serialized();
  write(full.substr(0, full.size() - 3));
  EXPECT_EQ(refusal(OctreeFormat::full), "data");
  write(full + "x");
  EXPECT_EQ(refusal(OctreeFormat::full), "data");
  smallMap().writeBinary(file_);
  const std::string binary = readBytes(file_);
  write(binary.substr(0, binary.size() - 1));
  EXPECT_EQ(refusal(OctreeFormat::binary), "data");
  write(binary + std::string(2, '\0'));
  EXPECT_EQ(refusal(OctreeFormat::binary), "data");
}

TEST_F(OctreeFile, HeaderEditsAreRefusedByTheirField) {
  const std::string full = smallMap().serialized();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string edited = full;
    edited.replace(edited.find(from), from.size(), to);
    return edited;
  };
  write(replaced("id OcTree", "id ColorOcTree"));
  EXPECT_EQ(refusal(OctreeFormat::full), "id");
  write(replaced("res 0.5", "res -0.5"));
  EXPECT_EQ(refusal(OctreeFormat::full), "res");
  write(replaced("size ", "size 1"));  // a leading 1: ten times as many nodes, or more
  EXPECT_EQ(refusal(OctreeFormat::full), "size");
  write(replaced("size ", "size x"));
  EXPECT_EQ(refusal(OctreeFormat::full), "size");
  write(full.substr(0, full.find("data")));
  EXPECT_EQ(refusal(OctreeFormat::full), "data");
}

TEST_F(OctreeFile, ANonFiniteLogOddsIsRefused) {
  std::string full = smallMap().serialized();
  const std::size_t data = full.find("data\n") + 5;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(full.data() + data, &nan, sizeof nan);  // the root's log-odds
  write(full);
  EXPECT_EQ(refusal(OctreeFormat::full), "data");
}

// 17 nested inner nodes: OctoMap would read past its 16 levels (and recurse without bound).
TEST_F(OctreeFile, NodesBelowTheTreeDepthAreRefused) {
  std::string deep = "# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.5\ndata\n";
  for (int level = 0; level < 17; ++level) deep += std::string("\x03\x00", 2);
  deep += std::string("\x02\x00", 2);
  write(deep);
  EXPECT_EQ(refusal(OctreeFormat::binary), "data");
}

TEST_F(OctreeFile, DevicesAndMissingFilesAreRefused) {
  EXPECT_THROW(checkOctreeFile("/dev/zero", OctreeFormat::full), InputError);
  EXPECT_THROW(checkOctreeFile("/nonexistent/map.bt", OctreeFormat::binary), InputError);
}

}  // namespace
}  // namespace peacock::env
