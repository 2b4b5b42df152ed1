#include "env/world/world_cache.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

namespace fs = std::filesystem;

const std::string kMaze = PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world";

// Points PEACOCK_CACHE_DIR at a fresh folder for one test and restores the variable.
class ScopedCacheDir {
 public:
  ScopedCacheDir()
      : dir_(fs::temp_directory_path() /
             ("peacock_world_cache_test_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    if (const char* old = std::getenv("PEACOCK_CACHE_DIR")) previous_ = old;
    ::setenv("PEACOCK_CACHE_DIR", dir_.c_str(), 1);
  }
  ~ScopedCacheDir() {
    if (previous_) {
      ::setenv("PEACOCK_CACHE_DIR", previous_->c_str(), 1);
    } else {
      ::unsetenv("PEACOCK_CACHE_DIR");
    }
    fs::remove_all(dir_);
  }
  ScopedCacheDir(const ScopedCacheDir&) = delete;
  ScopedCacheDir& operator=(const ScopedCacheDir&) = delete;
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::optional<std::string> previous_;
};

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Field by field and bit for bit (== on doubles: a cached world must not round anything).
void expectSameShapes(const std::vector<Shape>& a, const std::vector<Shape>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a[i].model, b[i].model);
    EXPECT_EQ(a[i].link, b[i].link);
    EXPECT_EQ(a[i].collision, b[i].collision);
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_TRUE((a[i].pose.matrix().array() == b[i].pose.matrix().array()).all());
    EXPECT_TRUE((a[i].box_size.array() == b[i].box_size.array()).all());
    EXPECT_EQ(a[i].radius, b[i].radius);
    EXPECT_EQ(a[i].length, b[i].length);
    EXPECT_TRUE((a[i].plane_normal.array() == b[i].plane_normal.array()).all());
    EXPECT_TRUE((a[i].plane_size.array() == b[i].plane_size.array()).all());
  }
}

CachedWorld oddWorld() {
  CachedWorld world;
  Shape s;
  s.model = "a::b with spaces\nand a newline";
  s.link = "";
  s.collision = std::string("nul\0inside", 10);
  s.type = ShapeType::cylinder;
  s.pose.linear() =
      Eigen::AngleAxisd(0.1234567891234, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  s.pose.translation() = Eigen::Vector3d(1.0 / 3.0, -1e-300, 7e300);
  s.radius = std::nextafter(0.5, 1.0);
  s.length = 2.0 / 7.0;
  world.shapes.push_back(s);
  s.type = ShapeType::plane;
  s.plane_normal = Eigen::Vector3d(0.0, -0.0, 1.0);
  s.plane_size = Eigen::Vector2d(100.0, 0.1);
  world.shapes.push_back(s);
  world.console = "Warning: something sdformat said\n";
  return world;
}

TEST(WorldCache, EncodeDecodeIsExact) {
  const CachedWorld world = oddWorld();
  const std::optional<CachedWorld> back = WorldCache::decode(WorldCache::encode(world));
  ASSERT_TRUE(back.has_value());
  expectSameShapes(world.shapes, back->shapes);
  EXPECT_EQ(back->console, world.console);
}

TEST(WorldCache, RejectsTruncatedOrCorruptedBytes) {
  const std::string bytes = WorldCache::encode(oddWorld());
  EXPECT_FALSE(WorldCache::decode(bytes.substr(0, bytes.size() - 1)).has_value());
  EXPECT_FALSE(WorldCache::decode("").has_value());
  for (const std::size_t at : {std::size_t{0}, bytes.size() / 2, bytes.size() - 1}) {
    std::string corrupted = bytes;
    corrupted[at] = static_cast<char>(corrupted[at] ^ 0x10);
    EXPECT_FALSE(WorldCache::decode(corrupted).has_value()) << "byte " << at;
  }
}

TEST(WorldCache, KeyDependsOnEveryByteOfTheWorld) {
  const std::string maze = readAll(kMaze);
  std::string changed = maze;
  changed[changed.size() / 2] = static_cast<char>(changed[changed.size() / 2] + 1);
  EXPECT_EQ(WorldCache::keyOf(maze), WorldCache::keyOf(maze));
  EXPECT_NE(WorldCache::keyOf(maze), WorldCache::keyOf(changed));
  EXPECT_NE(WorldCache::keyOf(maze), WorldCache::keyOf(maze + " "));
}

TEST(WorldCache, OnlyWorldsWithoutIncludesAreCacheable) {
  EXPECT_TRUE(WorldCache::cacheable(readAll(kMaze)));
  EXPECT_FALSE(WorldCache::cacheable("<world><include><uri>model://x</uri></include></world>"));
  EXPECT_FALSE(WorldCache::cacheable("<!-- <include> --><world/>"));
}

TEST(WorldCache, EnvironmentChoosesTheDirectoryAndEmptyDisables) {
  const ScopedCacheDir scoped;
  EXPECT_EQ(WorldCache::fromEnvironment().dir(), scoped.dir());
  ::setenv("PEACOCK_CACHE_DIR", "", 1);
  EXPECT_FALSE(WorldCache::fromEnvironment().enabled());
  const WorldCache disabled({});
  disabled.store(1, oddWorld());
  EXPECT_FALSE(disabled.find(1).has_value());
}

TEST(WorldCache, StoreThenFindGivesTheSameWorld) {
  const ScopedCacheDir scoped;
  const WorldCache cache = WorldCache::fromEnvironment();
  EXPECT_FALSE(cache.find(42).has_value());
  cache.store(42, oddWorld());
  const std::optional<CachedWorld> found = cache.find(42);
  ASSERT_TRUE(found.has_value());
  expectSameShapes(found->shapes, oddWorld().shapes);
  EXPECT_FALSE(cache.find(43).has_value());
}

TEST(WorldCache, LoadWorldFromTheCacheEqualsSdformatsWorld) {
  const ScopedCacheDir scoped;
  ::setenv("PEACOCK_CACHE_DIR", "", 1);
  const World parsed = loadWorld(kMaze);  // no cache: sdformat
  ::setenv("PEACOCK_CACHE_DIR", scoped.dir().c_str(), 1);
  const World first = loadWorld(kMaze);  // miss: sdformat, then stored
  const WorldCache cache = WorldCache::fromEnvironment();
  ASSERT_EQ(WorldCache::keyOfFile(kMaze), WorldCache::keyOf(readAll(kMaze)));
  const fs::path entry = cache.entryFile(WorldCache::keyOf(readAll(kMaze)));
  ASSERT_TRUE(fs::exists(entry));
  const World second = loadWorld(kMaze);  // hit
  expectSameShapes(parsed.shapes, first.shapes);
  expectSameShapes(parsed.shapes, second.shapes);
  EXPECT_EQ(second.source_file, parsed.source_file);
}

TEST(WorldCache, LoadWorldReadsTheEntryNotTheFile) {
  // An entry is trusted by its key: a different (valid) entry under the maze's key is what
  // loadWorld returns, which shows that a hit skips sdformat.
  const ScopedCacheDir scoped;
  const WorldCache cache = WorldCache::fromEnvironment();
  cache.store(WorldCache::keyOf(readAll(kMaze)), oddWorld());
  expectSameShapes(loadWorld(kMaze).shapes, oddWorld().shapes);
}

}  // namespace
}  // namespace peacock::env
