// Names that become output folders are checked for the file system at load (issue 26, class
// 5): at most 200 bytes, none of xstiff's own output file names, located at file:line:col with
// the key path, so a run never starts that cannot be written.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "scenario/folder_names.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

const std::string kHead = "model: " + test::SourcePath("models/double_pendulum.xml") +
                          "\nduration: 0.1\nstiffness: {law: diagonal, k: [20, 20]}\n";

std::string LoadError(const std::string& yaml) {
  try {
    LoadScenarioText(yaml, "names.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FolderNames, AVariantNameOfTooManyBytesIsRefusedWhereItIsWritten) {
  const std::string error = LoadError(kHead + "variants:\n  " + std::string(254, 'v') + ": {duration: 0.2}\n");
  EXPECT_NE(error.find("names.yaml:5:3: variants." + std::string(254, 'v')), std::string::npos) << error;
  EXPECT_NE(error.find("254 bytes long; a name is at most 200 bytes"), std::string::npos) << error;
  EXPECT_EQ(LoadError(kHead + "variants:\n  " + std::string(200, 'v') + ": {duration: 0.2}\n"), "");  // the limit itself
}

TEST(FolderNames, AScenarioNameOfTooManyBytesIsRefused) {
  const std::string error = LoadError("name: " + std::string(300, 'n') + "\n" + kHead);
  EXPECT_NE(error.find("names.yaml:1:7: name:"), std::string::npos) << error;
  EXPECT_NE(error.find("300 bytes long"), std::string::npos) << error;
}

TEST(FolderNames, ASweepLabelOrRunNameOfTooManyBytesIsRefused) {
  const std::string label = LoadError(kHead + "sweep:\n  k:\n    values: [10, 20]\n    set: stiffness.k\n    labels: [a, " +
                                      std::string(254, 'l') + "]\n");
  EXPECT_NE(label.find("names.yaml:8:17: sweep.k.labels"), std::string::npos) << label;
  EXPECT_NE(label.find("254 bytes long"), std::string::npos) << label;
  // each label short enough, the run's name (axis=label_axis=label) not
  const std::string a(120, 'a'), b(120, 'b');
  const std::string run = LoadError(kHead + "sweep:\n  k:\n    values: [10]\n    set: stiffness.k\n    labels: [" + a +
                                    "]\n  t:\n    values: [0.1]\n    set: duration\n    labels: [" + b + "]\n");
  EXPECT_NE(run.find("names.yaml:4:1: sweep:"), std::string::npos) << run;
  EXPECT_NE(run.find("the run name 'k=aaaa"), std::string::npos) << run;
  EXPECT_NE(run.find("shorten the axis names or labels"), std::string::npos) << run;
}

TEST(FolderNames, XstiffsOwnOutputNamesAreRefusedAsVariantOrScenarioNames) {
  for (const std::string name : {"comparison.md", "comparison.json", "phase_compare.png", "summary.json", "summary.md",
                                 "shard.json", "report.html", "metrics.json", "timeseries.csv", "complete.json",
                                 "frames", "starts", "sweep_fit_min.png", "fig03_04.svg", "Comparison.MD"}) {
    const std::string variant = LoadError(kHead + "variants:\n  " + name + ": {duration: 0.2}\n");
    EXPECT_NE(variant.find("names.yaml:5:3: variants." + name + ": '" + name + "' is the name of a file xstiff writes"),
              std::string::npos)
        << variant;
    const std::string scenario = LoadError("name: " + name + "\n" + kHead);
    EXPECT_NE(scenario.find("names.yaml:1:7: name: '" + name + "' is the name of a file xstiff writes"), std::string::npos)
        << scenario;
  }
  // names near them are fine
  for (const std::string name : {"comparison", "summary", "metrics.json2", "fig3", "sweep_a"}) {
    EXPECT_EQ(LoadError(kHead + "variants:\n  " + name + ": {duration: 0.2}\n"), "") << name;
  }
}

TEST(FolderNames, BadCharactersAreStillRefused) {
  for (const std::string name : {"a/b", "a b", "..", "caf\xC3\xA9"}) {
    const std::string error = LoadError(kHead + "variants:\n  \"" + name + "\": {duration: 0.2}\n");
    EXPECT_NE(error.find("expected letters, digits"), std::string::npos) << name << ": " << error;
  }
}

TEST(FolderNames, TheProblemIsEmptyForAnOrdinaryName) {
  EXPECT_EQ(FolderNameProblem("fig02_free_oscillation"), "");
  EXPECT_EQ(FolderNameProblem(std::string(kMaxFolderNameBytes, 'x')), "");
  EXPECT_NE(FolderNameProblem(std::string(kMaxFolderNameBytes + 1, 'x')), "");
}

}  // namespace
}  // namespace xstiff
