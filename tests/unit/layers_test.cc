// The layer table of docs/architecture.md against the code: every folder of lib/ has a layer,
// and every `#include "folder/…"` in lib/ names its own folder or one of a lower layer. The
// build enforces the same through the libraries' include roots (CMakeLists.txt); this test
// keeps the documented table and the code in step.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "test_support.h"

namespace xstiff::test {
namespace {

namespace fs = std::filesystem;

// folder → layer, from the rows "| N | folder | … |" of the table
std::map<std::string, int> DocumentedLayers() {
  std::map<std::string, int> layers;
  std::istringstream doc(ReadText(SourcePath("docs/architecture.md")));
  const std::regex row(R"(^\| (\d+) \| ([a-z_]+) \|)");
  std::smatch m;
  for (std::string line; std::getline(doc, line);) {
    if (std::regex_search(line, m, row)) layers[m[2]] = std::stoi(m[1]);
  }
  return layers;
}

std::set<std::string> LibFolders() {
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(SourcePath("lib"))) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  return folders;
}

TEST(Layers, EveryLibFolderHasALayerInTheTable) {
  const std::map<std::string, int> layers = DocumentedLayers();
  ASSERT_FALSE(layers.empty()) << "no layer table found in docs/architecture.md";
  for (const std::string& folder : LibFolders()) EXPECT_TRUE(layers.count(folder)) << "lib/" << folder;
  for (const auto& [folder, layer] : layers) EXPECT_TRUE(LibFolders().count(folder)) << "table row " << folder;
}

TEST(Layers, IncludesPointOnlyToLowerLayers) {
  const std::map<std::string, int> layers = DocumentedLayers();
  const std::regex include(R"(^\s*#\s*include\s+"([a-z_]+)/[^"]+")");
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(SourcePath("lib"))) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
    const std::string folder = fs::relative(entry.path(), SourcePath("lib")).begin()->string();
    std::istringstream text(ReadText(entry.path()));
    std::smatch m;
    int line_number = 0;
    for (std::string line; std::getline(text, line);) {
      ++line_number;
      if (!std::regex_search(line, m, include)) continue;
      const std::string target = m[1];
      if (target == folder || !layers.count(target)) continue;  // own folder; not a lib/ folder
      ++checked;
      EXPECT_LT(layers.at(target), layers.at(folder))
          << entry.path().string() << ":" << line_number << ": lib/" << folder << " (layer " << layers.at(folder)
          << ") includes lib/" << target << " (layer " << layers.at(target) << ")";
    }
  }
  EXPECT_GT(checked, 100) << "the include lines of lib/ were not found";
}

}  // namespace
}  // namespace xstiff::test
