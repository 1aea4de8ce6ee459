// The layering of docs/architecture.md, checked on the sources: every #include of a file under
// src/hexapod/<layer>/ names a header of its own layer or of a layer it may depend on, as
// "hexapod/<layer>/name.hpp"; no include runs upward, between the siblings design and
// calibration, or around the table through a relative path. The CMake targets enforce the same
// table when compiling (a layer's include root shows only the layers it links); this test also
// catches what only a sibling's build would see, and names the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace hexapod::layers_test {

namespace fs = std::filesystem;

// Each layer and the layers it may include (itself included).
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {"core"}},
    {"analysis", {"core", "analysis"}},
    {"solvers", {"core", "solvers"}},
    {"design", {"core", "analysis", "solvers", "design"}},
    {"calibration", {"core", "analysis", "calibration"}},
    {"io", {"core", "analysis", "solvers", "design", "calibration", "io"}},
    {"cli", {"core", "analysis", "solvers", "design", "calibration", "io", "cli"}},
};

struct Include {
  std::string file;  // relative to src/hexapod
  int line = 0;
  std::string header;
  bool quoted = false;
};

std::vector<Include> includes_under(const fs::path& root) {
  const std::regex directive(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> found;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".cpp" && ext != ".in")) continue;
    std::ifstream in(entry.path());
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
      std::smatch m;
      if (std::regex_search(text, m, directive))
        found.push_back({fs::relative(entry.path(), root).string(), line, m[2], m[1] == "\""});
    }
  }
  return found;
}

// The layer a header of the project belongs to ("hexapod/<layer>/..."), or "" for another one.
std::string layer_of(const std::string& header) {
  const std::regex project(R"(^hexapod/([a-z_]+)/[A-Za-z0-9_]+\.hpp$)");
  std::smatch m;
  return std::regex_match(header, m, project) ? m[1].str() : "";
}

TEST(Layers, EveryLayerDirectoryIsInTheTable) {
  const fs::path root = fs::path(HEXAPOD_SOURCE_DIR) / "src" / "hexapod";
  int layers = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    ++layers;
    EXPECT_TRUE(kAllowed.count(entry.path().filename().string()))
        << entry.path() << " is a layer docs/architecture.md and this table do not know";
  }
  EXPECT_EQ(layers, static_cast<int>(kAllowed.size()));
}

TEST(Layers, NoIncludeRunsUpwardOrBetweenSiblings) {
  const fs::path root = fs::path(HEXAPOD_SOURCE_DIR) / "src" / "hexapod";
  const std::vector<Include> found = includes_under(root);
  int project_includes = 0;
  for (const Include& include : found) {
    const std::string from = include.file.substr(0, include.file.find('/'));
    const std::string where = "src/hexapod/" + include.file + ":" + std::to_string(include.line);
    const std::string to = layer_of(include.header);
    if (to.empty()) {
      // Not a header of the project: a system or third-party one, in angle brackets.
      EXPECT_FALSE(include.quoted)
          << where << ": \"" << include.header
          << "\" is neither \"hexapod/<layer>/name.hpp\" nor a <system> header";
      continue;
    }
    ++project_includes;
    EXPECT_TRUE(include.quoted) << where << ": <" << include.header << "> should be quoted";
    ASSERT_TRUE(kAllowed.count(from)) << where;
    EXPECT_TRUE(kAllowed.at(from).count(to))
        << where << ": " << from << " includes " << include.header << ", a header of " << to
        << " (docs/architecture.md: " << from << " sees only the layers below it)";
    EXPECT_TRUE(fs::exists(root.parent_path() / include.header)) << where << ": no such header";
  }
  // Not vacuous: the sources include their own headers several hundred times.
  EXPECT_GT(project_includes, 300);
}

TEST(Layers, TheCheckRejectsAnUpwardInclude) {
  // The check itself, on a made-up tree: analysis including io and design including calibration.
  const fs::path root = fs::temp_directory_path() / "hexapod_layers_test";
  fs::remove_all(root);
  fs::create_directories(root / "analysis");
  std::ofstream(root / "analysis" / "a.cpp") << "#include \"hexapod/io/x.hpp\"\n";
  const std::vector<Include> found = includes_under(root);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].line, 1);
  EXPECT_EQ(layer_of(found[0].header), "io");
  EXPECT_FALSE(kAllowed.at("analysis").count("io"));
  EXPECT_FALSE(kAllowed.at("design").count("calibration"));
  EXPECT_FALSE(kAllowed.at("calibration").count("design"));
  EXPECT_FALSE(kAllowed.at("solvers").count("analysis"));
  fs::remove_all(root);
}

}  // namespace hexapod::layers_test
