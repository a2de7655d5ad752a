// The resolved scenario (scenario.yaml, saved beside every run) loads again and resolves to
// the same text: load → ResolvedScenarioYaml → load → ResolvedScenarioYaml is a fixed point,
// for every shipped scenario and every variant, in memory (what the shipped files leave out,
// and a saved scenario run again by the CLI: tests/e2e/scenario_roundtrip_test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "common/errors.h"
#include "output/provenance.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"
#include "resolved_scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

using test::ExpectFixedPoint;
using test::LoadResolved;
using test::SavedPath;

// ctest runs the tests from the repository root; a batch is run from there too
// (`xstiff batch scenarios/`), so model paths are relative to the working folder.
TEST(ResolvedScenario, EveryShippedVariantLoadsBackToTheSameText) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator("scenarios")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 9u);
  size_t runs = 0;
  for (const fs::path& file : files) {
    const ScenarioFile f = LoadScenarioFile(file.string());
    for (const Scenario& s : f.variants) {
      EXPECT_EQ(s.model.rfind("models/", 0), 0u) << s.model;  // relative: the case a saved file must handle
      ExpectFixedPoint(s);
      ++runs;
    }
  }
  EXPECT_GE(runs, 40u);  // the sweeps expand to most of the paper batch's runs
}

std::string LoadError(const std::string& yaml) {
  try {
    LoadScenarioText(yaml, "saved.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ResolvedScenario, ResolvedKeysBelongToAResolvedScenarioOfOneRun) {
  const std::string model = "model: " + test::SourcePath("models/double_pendulum.xml") + "\nstiffness: {law: none}\n";
  EXPECT_TRUE(std::regex_search(LoadError(model + "variant: a\n"),
                                std::regex(R"(saved\.yaml:3:10: variant: only in a resolved scenario \(one that has source_file:)")))
      << LoadError(model + "variant: a\n");
  EXPECT_TRUE(std::regex_search(LoadError(model + "source_file: s.yaml\nvariants: {a: {}}\n"),
                                std::regex(R"(saved\.yaml:4:11: variants: a resolved scenario \(it has source_file:\) is one run)")))
      << LoadError(model + "source_file: s.yaml\nvariants: {a: {}}\n");
  EXPECT_TRUE(std::regex_search(LoadError(model + "source_file: s.yaml\nvariant: a/b\n"),
                                std::regex(R"(saved\.yaml:4:10: variant: expected letters, digits)")));
  // a resolved scenario keeps its source, not the file it was loaded from
  const ScenarioFile f = LoadScenarioText(model + "source_file: scenarios/s.yaml\nsource_hash: 0123456789abcdef\nvariant: b\n",
                                          "out/s/b/scenario.yaml");
  EXPECT_EQ(f.variants.at(0).variant, "b");
  EXPECT_EQ(f.variants.at(0).source_file, "scenarios/s.yaml");
  EXPECT_EQ(f.variants.at(0).source_hash, "0123456789abcdef");
  EXPECT_EQ(f.hash, HashHex(model + "source_file: scenarios/s.yaml\nsource_hash: 0123456789abcdef\nvariant: b\n"));
}

}  // namespace
}  // namespace xstiff
