// The repository as a newcomer reads it: the README's layout table against the tree, folder
// sizes, a test beside every source, and the docs' headings that comments cite.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

const fs::path kRoot = PEACOCK_SOURCE_DIR;
const std::vector<std::string> kSourceTops = {"env", "planners", "metrics", "bench"};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string fromRoot(const fs::path& path) { return fs::relative(path, kRoot).generic_string(); }

bool isSource(const fs::path& path) {
  return path.extension() == ".cpp" || path.extension() == ".hpp";
}

// Folders below `top` that directly hold a .cpp or .hpp file, relative to the root.
std::set<std::string> sourceFolders(const std::string& top) {
  std::set<std::string> folders;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / top))
    if (entry.is_regular_file() && isSource(entry.path()))
      folders.insert(fromRoot(entry.path().parent_path()));
  return folders;
}

// The README's "## Layout" section.
std::string layoutSection() {
  const std::string readme = readText(kRoot / "README.md");
  const auto begin = readme.find("\n## Layout");
  EXPECT_NE(begin, std::string::npos) << "README.md has no \"## Layout\" section";
  if (begin == std::string::npos) return "";
  const auto end = readme.find("\n## ", begin + 1);
  return readme.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// Each table row's first cell: the folders it names (`a/`, `b/`), and the row's whole text.
std::map<std::string, std::string> layoutRows() {
  std::map<std::string, std::string> rows;
  std::istringstream lines(layoutSection());
  const std::regex folder("`([a-z_/]+/)`");
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first_cell = line.substr(1, line.find('|', 1) - 1);
    for (std::sregex_iterator it(first_cell.begin(), first_cell.end(), folder), end; it != end;
         ++it) {
      std::string name = (*it)[1];
      name.pop_back();  // "env/core/" -> "env/core"
      rows[name] = line;
    }
  }
  return rows;
}

TEST(RepositoryLayout, TheReadmeTableNamesEverySourceFolderAndOnlyFoldersThatExist) {
  const auto rows = layoutRows();
  ASSERT_FALSE(rows.empty());
  for (const auto& [folder, row] : rows)
    EXPECT_TRUE(fs::is_directory(kRoot / folder)) << "the layout table names " << folder;
  for (const std::string& top : kSourceTops) {
    for (const std::string& folder : sourceFolders(top)) {
      if (rows.count(folder)) continue;
      // A subfolder may be named in its parent's row instead ("`common/`" in planners/'s).
      const fs::path path(folder);
      const auto parent = rows.find(path.parent_path().generic_string());
      const bool in_parent_row =
          parent != rows.end() &&
          parent->second.find("`" + path.filename().string() + "/`") != std::string::npos;
      EXPECT_TRUE(in_parent_row) << folder << " holds sources but the README's layout table "
                                 << "does not name it";
    }
  }
}

TEST(RepositoryLayout, TestFoldersMirrorSourceFolders) {
  const std::set<std::string> own = {"tests/fuzz", "tests/layering", "tests/repository"};
  std::set<std::string> sources;
  for (const std::string& top : kSourceTops)
    for (const std::string& folder : sourceFolders(top)) sources.insert(folder);
  for (const std::string& folder : sourceFolders("tests")) {
    // tests/ and tests/<top>/ themselves hold helpers and the tests that span libraries.
    if (own.count(folder) || folder == "tests" || fs::path(folder).parent_path() == "tests")
      continue;
    EXPECT_TRUE(sources.count(folder.substr(std::string("tests/").size())))
        << folder << " mirrors no source folder";
  }
}

TEST(RepositoryLayout, EveryLibrarySourceHasItsTestFile) {
  for (const std::string& top : kSourceTops) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / top)) {
      const fs::path& path = entry.path();
      if (path.extension() != ".cpp") continue;
      const std::string rel = fromRoot(path);
      // Programs' mains and microbenchmarks are not library sources.
      if (rel.ends_with("_main.cpp") || rel.rfind("bench/micro/", 0) == 0) continue;
      const fs::path test = kRoot / "tests" / (rel.substr(0, rel.size() - 4) + "_test.cpp");
      EXPECT_TRUE(fs::exists(test)) << rel << " has no " << fromRoot(test);
    }
  }
}

// "One concept per file" keeps a folder readable only while it stays small.
TEST(RepositoryLayout, NoSourceFolderHoldsMoreThanTwentyTwoFilesDirectly) {
  for (const char* top : {"env", "planners", "metrics", "bench", "tests"}) {
    std::map<std::string, int> counts;
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / top))
      if (entry.is_regular_file() && isSource(entry.path()))
        ++counts[fromRoot(entry.path().parent_path())];
    for (const auto& [folder, count] : counts)
      EXPECT_LE(count, 22) << folder << " holds " << count << " source files";
  }
}

// Collapses a citation that a comment wraps over lines ("Fair\n// baselines").
std::string joinedText(std::string text) {
  text = std::regex_replace(text, std::regex(R"(\s*\n\s*(///|//|#)?\s*)"), " ");
  return std::regex_replace(text, std::regex(R"(\s+)"), " ");
}

std::vector<std::string> headingsOf(const fs::path& doc) {
  std::vector<std::string> headings;
  std::istringstream lines(readText(doc));
  const std::regex heading(R"(^#+\s+(.*?)\s*$)");
  std::smatch match;
  for (std::string line; std::getline(lines, line);)
    if (std::regex_match(line, match, heading)) headings.push_back(match[1]);
  return headings;
}

bool skippedFolder(const fs::path& dir) {
  const std::string name = dir.filename().string();
  return name == ".git" || name.rfind("build", 0) == 0 || name == "corpus" || name == "findings" ||
         fs::exists(dir / "CMakeCache.txt");
}

// Files whose comments cite the docs: sources, scripts, scenario and suite files.
std::vector<fs::path> citingFiles() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(kRoot); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->is_directory() && skippedFolder(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    const fs::path& path = it->path();
    const std::string ext = path.extension().string();
    if (!it->is_regular_file() || path.parent_path() == kRoot / "tests" / "repository") continue;
    if (ext == ".cpp" || ext == ".hpp" || ext == ".sh" || ext == ".py" || ext == ".yaml" ||
        path.filename() == "CMakeLists.txt" || path.filename() == "run")
      files.push_back(path);
  }
  return files;
}

TEST(DocCitations, EveryCitedHeadingExists) {
  // `docs/x.md "Heading"` (or README "Heading"): the file exists and has a heading that starts
  // with the cited words; a bare docs/x.md must exist.
  const std::regex cited(R"((README|docs/[a-z_/]+\.md)( section)? "([^"]*)\")");
  const std::regex bare(R"(docs/[a-z_/]+\.md)");
  int citations = 0;
  for (const fs::path& file : citingFiles()) {
    const std::string text = readText(file);
    for (std::sregex_iterator it(text.begin(), text.end(), bare), end; it != end; ++it)
      EXPECT_TRUE(fs::exists(kRoot / it->str())) << fromRoot(file) << " cites " << it->str();
    for (std::sregex_iterator it(text.begin(), text.end(), cited), end; it != end; ++it) {
      ++citations;
      const std::string doc = (*it)[1] == "README" ? "README.md" : (*it)[1].str();
      const std::string heading = joinedText((*it)[3]);
      if (!fs::exists(kRoot / doc)) {
        ADD_FAILURE() << fromRoot(file) << " cites " << doc << ", which does not exist";
        continue;
      }
      const auto headings = headingsOf(kRoot / doc);
      const bool found = std::any_of(headings.begin(), headings.end(),
                                     [&](const auto& h) { return h.rfind(heading, 0) == 0; });
      EXPECT_TRUE(found) << fromRoot(file) << " cites " << doc << " \"" << heading
                         << "\", which is not a heading there";
    }
  }
  EXPECT_GT(citations, 20);  // the walk found the tree's citations
}

}  // namespace
