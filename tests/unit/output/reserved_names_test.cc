// The names the loader refuses as scenario or variant names (scenario/folder_names.h) hold
// every file and folder name output/output_layout.h builds, so a new output file cannot be
// forgotten there (issue 26, class 5).
#include <gtest/gtest.h>

#include <filesystem>

#include "output/output_layout.h"
#include "scenario/folder_names.h"
#include "scenario/replay_file.h"

namespace xstiff {
namespace {

std::string NameOf(const std::string& path) { return std::filesystem::path(path).filename().string(); }

TEST(ReservedNames, EveryNameTheLayoutBuildsIsReserved) {
  const OutputLayout out("results");
  const ScenarioFolder scenario = out.ScenarioDir("s");
  const VariantFolder run = out.VariantDir("s", "v");
  const std::vector<std::string> built = {
      out.SummaryJson(), out.SummaryMd(), out.ShardJson(), out.ReportMd(), out.ReportHtml(),
      scenario.ComparisonJson(), scenario.ComparisonMd(), scenario.PhaseCompare(), scenario.SweepPlot("fit_min"),
      scenario.PaperFigure("fig03_04", "svg"), scenario.PaperFigure("fig10_11", "pdf"), scenario.PictureSeries(7, "v"), scenario.PictureOverlay(7, "v"),
      (std::filesystem::path(run.dir()) / ReplayFileName(0)).string(), (std::filesystem::path(run.dir()) / ReplayFileName(1)).string(),
      std::filesystem::path(scenario.CompareFrames()).parent_path().string(),  // compare/
      run.Timeseries(false), run.Timeseries(true), run.Metrics(), run.CompletionMarker(), run.ScenarioYaml(),
      run.PhasePortrait(), run.EePath(), run.TimeseriesFigure(), run.Frames(), run.Video(), run.Parts("start")};
  for (const std::string& path : built) {
    EXPECT_NE(FolderNameProblem(NameOf(path)), "") << NameOf(path) << " is written by xstiff but not reserved";
  }
}

}  // namespace
}  // namespace xstiff
