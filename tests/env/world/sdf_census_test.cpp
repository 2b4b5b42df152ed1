#include "env/world/sdf_census.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/world/world_loader.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::env {
namespace {

namespace fs = std::filesystem;

const std::string kData = PEACOCK_SOURCE_DIR "/tests/env/data/";

// A scratch folder with model folders (models/NAME/model.sdf) and world files, removed after.
class ModelTree {
 public:
  ModelTree() : root_(testing::uniqueTempPath("peacock_sdf_census")) {
    fs::create_directories(root_ / "models");
  }
  ~ModelTree() { fs::remove_all(root_); }
  ModelTree(const ModelTree&) = delete;
  ModelTree& operator=(const ModelTree&) = delete;

  // A model whose body (links, includes) is `body`.
  void model(const std::string& name, const std::string& body) const {
    fs::create_directories(root_ / "models" / name);
    std::ofstream(root_ / "models" / name / "model.sdf")
        << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<model name=\"" << name << "\">\n"
        << body << "</model>\n</sdf>\n";
  }
  fs::path world(const std::string& body, const std::string& version = "1.6") const {
    const fs::path file = root_ / "world.sdf";
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf version=\"" << version
                        << "\">\n<world name=\"w\">\n"
                        << body << "</world>\n</sdf>\n";
    return file;
  }
  UriResolver resolver() const {
    const fs::path models = root_ / "models";
    return [models](const std::string& uri) -> std::string {
      const fs::path dir = models / uri.substr(std::string("model://").size());
      return fs::exists(dir) ? dir.string() : "";
    };
  }
  fs::path models() const { return root_ / "models"; }

 private:
  fs::path root_;
};

std::string include(const std::string& name) {
  return "<include><uri>model://" + name + "</uri></include>\n";
}

std::string box(int i) {
  return "<link name=\"l" + std::to_string(i) +
         "\"><collision name=\"c\"><geometry><box><size>1 1 1</size></box></geometry>"
         "</collision></link>\n";
}

InputError censusError(const fs::path& file, const UriResolver& resolve) {
  try {
    checkSdfCensus(file, resolve);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << file;
  return InputError("", 0, "", "none");
}

TEST(SdfCensus, CountsModelsAndCollisionsThroughIncludes) {
  const ModelTree tree;
  tree.model("crate", box(0));
  tree.model("pair", include("crate") + include("crate"));
  const SdfCensus census =
      checkSdfCensus(tree.world(include("pair") + include("crate")), tree.resolver());
  EXPECT_EQ(census.models, 4);  // pair, its two crates, the world's own crate
  EXPECT_EQ(census.collisions, 3);
}

TEST(SdfCensus, CommentedOutElementsDoNotCount) {
  const ModelTree tree;
  tree.model("crate", box(0) + "<!-- " + box(1) + " -->\n");
  EXPECT_EQ(checkSdfCensus(tree.world(include("crate")), tree.resolver()).collisions, 1);
}

// Issue 14: an include leading back to itself grew past 3 GB and never returned.
TEST(SdfCensus, DirectIncludeCycleIsReportedWithTheChain) {
  const ModelTree tree;
  tree.model("loop", box(0) + include("loop"));
  const InputError error = censusError(tree.world(include("loop")), tree.resolver());
  EXPECT_EQ(error.field(), "include/uri");
  EXPECT_NE(error.message().find("model://loop -> model://loop"), std::string::npos)
      << error.what();
  EXPECT_NE(error.file().find("loop/model.sdf"), std::string::npos) << error.file();
  EXPECT_GT(error.line(), 0);
}

TEST(SdfCensus, IndirectIncludeCycleIsReportedWithTheChain) {
  const ModelTree tree;
  tree.model("a", include("b"));
  tree.model("b", include("c"));
  tree.model("c", include("a"));
  const InputError error = censusError(tree.world(include("a")), tree.resolver());
  EXPECT_NE(error.message().find("model://a -> model://b -> model://c -> model://a"),
            std::string::npos)
      << error.what();
}

TEST(SdfCensus, IncludesNestedTooDeepAreRefused) {
  const ModelTree tree;
  const int depth = limits::kMaxIncludeDepth + 1;
  for (int i = 0; i < depth; ++i)
    tree.model("m" + std::to_string(i),
               i + 1 < depth ? include("m" + std::to_string(i + 1)) : box(0));
  const InputError error = censusError(tree.world(include("m0")), tree.resolver());
  EXPECT_NE(error.message().find("nested deeper"), std::string::npos) << error.what();
}

TEST(SdfCensus, TooManyModelsAreRefusedBeforeSdformatLoadsThem) {
  const ModelTree tree;
  tree.model("empty", "<link name=\"l\"/>\n");  // no collision: only the count binds
  std::string body;
  for (int i = 0; i <= limits::kMaxWorldModels; ++i) body += include("empty");
  const InputError error = censusError(tree.world(body), tree.resolver());
  EXPECT_EQ(error.field(), "model");
  EXPECT_NE(error.message().find("more than 400 models"), std::string::npos) << error.what();
}

// Issue 27 item 3: 499 models of 10 box collisions each, inside both counts, took 2.0 GB.
TEST(SdfCensus, TheEstimatedLoadingMemoryIsBounded) {
  const ModelTree tree;
  std::string ten;
  for (int i = 0; i < 10; ++i) ten += box(i);
  tree.model("rack", ten);
  std::string body;
  for (int i = 0; i < 300; ++i)
    body += "<include><uri>model://rack</uri><name>r" + std::to_string(i) + "</name></include>\n";
  const InputError error = censusError(tree.world(body), tree.resolver());
  EXPECT_EQ(error.field(), "model");
  EXPECT_NE(error.message().find("models and 2440 collisions (with includes) would take sdformat"),
            std::string::npos)
      << error.what();
  EXPECT_NE(error.message().find("at most 1000 MB"), std::string::npos);
  body.clear();
  for (int i = 0; i < 100; ++i)
    body += "<include><uri>model://rack</uri><name>r" + std::to_string(i) + "</name></include>\n";
  EXPECT_EQ(checkSdfCensus(tree.world(body), tree.resolver()).collisions, 1000);
}

TEST(SdfCensus, TooManyCollisionsInOneLinkAreRefused) {
  const ModelTree tree;
  std::string link = "<model name=\"m\"><link name=\"l\">\n";
  for (int i = 0; i <= limits::kMaxWorldCollisions; ++i)
    link += "<collision name=\"c" + std::to_string(i) +
            "\"><geometry><sphere><radius>1</radius></sphere></geometry></collision>\n";
  link += "</link></model>\n";
  const InputError error = censusError(tree.world(link), tree.resolver());
  EXPECT_EQ(error.field(), "collision");
}

// Issue 14: version 99.0 printed a converter error, then ran and exited 0.
TEST(SdfCensus, VersionNewerThanLibsdformatIsRefused) {
  const ModelTree tree;
  const InputError error = censusError(tree.world(box(0), "99.0"), tree.resolver());
  EXPECT_EQ(error.field(), "sdf/version");
  EXPECT_EQ(error.line(), 2);
  EXPECT_NE(error.message().find("99.0"), std::string::npos);
  EXPECT_EQ(censusError(tree.world(box(0), "one"), tree.resolver()).field(), "sdf/version");
}

// Issue 27 item 1: the census matched raw text, so a cycle through file:// URIs or behind an
// XML character reference reached sdformat, which recursed to std::bad_alloc at 3.9 GB.
TEST(SdfCensus, ACycleThroughFileUrisIsReported) {
  const ModelTree tree;
  const fs::path a = tree.models() / "fa.sdf";
  const fs::path b = tree.models() / "fb.sdf";
  const auto includer = [](const fs::path& target) {
    return "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<model name=\"m\">\n<include><uri>"
           "file://" +
           target.string() + "</uri></include>\n</model>\n</sdf>\n";
  };
  std::ofstream(a) << includer(b);
  std::ofstream(b) << includer(a);
  const InputError error = censusError(a, tree.resolver());
  EXPECT_EQ(error.field(), "include/uri");
  EXPECT_EQ(error.line(), 4);
  EXPECT_NE(
      error.message().find("include cycle: file://" + b.string() + " -> file://" + a.string()),
      std::string::npos)
      << error.what();
  // The same through absolute paths without a scheme.
  std::ofstream(b) << includer(a).replace(includer(a).find("file://"), 7, "");
  EXPECT_NE(censusError(a, tree.resolver()).message().find("include cycle"), std::string::npos);
}

TEST(SdfCensus, ACycleBehindCharacterReferencesIsReported) {
  const ModelTree tree;
  tree.model("ea", "<include><uri>model&#58;//eb</uri></include>\n");
  tree.model("eb", "<include><uri>model&#x3a;//ea</uri></include>\n");
  const InputError error = censusError(
      tree.world("<include><uri><![CDATA[model://ea]]></uri></include>\n"), tree.resolver());
  EXPECT_NE(error.message().find("model://ea -> model://eb -> model://ea"), std::string::npos)
      << error.what();
}

TEST(SdfCensus, IncludesBehindCharacterReferencesCountTowardsTheModelLimit) {
  const ModelTree tree;
  tree.model("crate", box(0));
  std::string body;
  for (int i = 0; i <= limits::kMaxWorldModels; ++i)
    body +=
        "<include><uri>model&#58;//crate</uri><name>c" + std::to_string(i) + "</name></include>\n";
  EXPECT_EQ(censusError(tree.world(body), tree.resolver()).field(), "model");
}

TEST(SdfCensus, AnSdfWithoutAVersionIsNamed) {
  const ModelTree tree;
  const fs::path file = tree.models() / "no_version.sdf";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf>\n<world name=\"w\"/>\n</sdf>\n";
  const InputError error = censusError(file, tree.resolver());
  EXPECT_EQ(error.field(), "sdf/version");
  EXPECT_EQ(error.line(), 2);
}

TEST(SdfCensus, ProjectWorldsPass) {
  const UriResolver none = [](const std::string&) { return std::string(); };
  for (const char* world : {"env/worlds/peacock_maze.world", "env/worlds/tree_field.world",
                            "env/worlds/l_corridor.world", "env/worlds/narrow_corridor.world",
                            "env/worlds/open_field.world"}) {
    const SdfCensus census = checkSdfCensus(fs::path(PEACOCK_SOURCE_DIR) / world, none);
    EXPECT_GT(census.models, 0) << world;
  }
}

TEST(SdfCensus, WorldLoaderRefusesACycleWithTheChain) {
  const ModelTree tree;
  tree.model("loop", box(0) + include("loop"));
  tree.model("ea", "<include><uri>model&#58;//eb</uri></include>\n");
  tree.model("eb", "<include><uri>model&#58;//ea</uri></include>\n");
  for (const std::string& world : {include("loop"), include("ea")}) {
    try {
      loadWorld(tree.world(world), {tree.models()});
      ADD_FAILURE() << "loaded a cyclic world";
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("include cycle"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace peacock::env
