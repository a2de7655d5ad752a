#include "output/output_layout.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {

namespace fs = std::filesystem;

const char* VariantFolder::TimeseriesName(bool diverged) {
  return diverged ? "timeseries.diverged.csv" : "timeseries.csv";
}

std::string VariantFolder::File(const char* name) const { return (fs::path(dir_) / name).string(); }
std::string VariantFolder::Timeseries(bool diverged) const { return File(TimeseriesName(diverged)); }
std::string VariantFolder::Metrics() const { return File("metrics.json"); }
std::string VariantFolder::CompletionMarker() const { return File("complete.json"); }
std::string VariantFolder::ScenarioYaml() const { return File("scenario.yaml"); }
std::string VariantFolder::PhasePortrait() const { return File("phase_portrait.png"); }
std::string VariantFolder::EePath() const { return File("ee_path.png"); }
std::string VariantFolder::TimeseriesFigure() const { return File("timeseries.png"); }
std::string VariantFolder::Frames() const { return File("frames"); }
std::string VariantFolder::Video() const { return File("video.mp4"); }
std::string VariantFolder::Parts(const std::string& part) const { return File((part + "s").c_str()); }

std::string ScenarioFolder::ComparisonJson() const { return (fs::path(dir_) / "comparison.json").string(); }
std::string ScenarioFolder::ComparisonMd() const { return (fs::path(dir_) / "comparison.md").string(); }
std::string ScenarioFolder::PictureSeries(int figure, const std::string& variant) const {
  char stem[16];
  std::snprintf(stem, sizeof stem, "fig%02d_series_", figure);
  return (fs::path(dir_) / Component(dir_, "figure name", stem + variant + ".png")).string();
}
std::string ScenarioFolder::PictureOverlay(int figure, const std::string& variant) const {
  char stem[16];
  std::snprintf(stem, sizeof stem, "fig%02d_overlay_", figure);
  return (fs::path(dir_) / Component(dir_, "figure name", stem + variant + ".png")).string();
}
std::string ScenarioFolder::PhaseCompare() const { return (fs::path(dir_) / "phase_compare.png").string(); }
std::string ScenarioFolder::CompareFrames() const { return (fs::path(dir_) / "compare" / "frames").string(); }
std::string ScenarioFolder::CompareVideo() const { return (fs::path(dir_) / "compare" / "video.mp4").string(); }

std::string ScenarioFolder::SweepPlot(const std::string& metric) const {
  // no ':' in a file name (closure:joint2 → sweep_closure_joint2.png): it is a drive letter
  // on Windows, and a URL scheme to a Markdown viewer
  std::string name = metric;
  std::replace(name.begin(), name.end(), ':', '_');
  return (fs::path(dir_) / Component(dir_, "metric name", "sweep_" + name + ".png")).string();
}

std::string ScenarioFolder::PaperFigure(const std::string& stem, const std::string& extension) const {
  return (fs::path(dir_) / Component(dir_, "figure name", stem + "." + extension)).string();
}

ScenarioFolder OutputLayout::ScenarioDir(const std::string& scenario) const {
  return ScenarioFolder((fs::path(root_) / Component(root_, "scenario name", scenario)).string());
}

VariantFolder OutputLayout::VariantDir(const std::string& scenario, const std::string& variant) const {
  const std::string dir =
      (fs::path(root_) / Component(root_, "scenario name", scenario) / Component(root_, "variant name", variant)).string();
  if (!LexicallyInside(root_, dir)) {
    throw InputError(dir + ": the run's folder would lie outside the output folder " + root_);
  }
  return VariantFolder(dir);
}

std::string OutputLayout::SummaryJson() const { return (fs::path(root_) / "summary.json").string(); }
std::string OutputLayout::ShardJson() const { return (fs::path(root_) / "shard.json").string(); }
std::string OutputLayout::SummaryMd() const { return (fs::path(root_) / "summary.md").string(); }
std::string OutputLayout::ReportMd() const { return (fs::path(root_) / "report.md").string(); }
std::string OutputLayout::ReportHtml() const { return (fs::path(root_) / "report.html").string(); }
std::string OutputLayout::ResultsTableMd() const { return (fs::path(root_) / "results_table.md").string(); }

const std::string& Component(const std::string& root, const std::string& what, const std::string& name) {
  const char* why = name.empty()                   ? "it is empty"
                    : name == "." || name == ".."  ? "'.' and '..' name no folder of their own"
                    : !LexicallyInside(root, (fs::path(root) / name).string()) ? "it leads outside the output folder"
                                                                               : nullptr;
  if (why) {
    throw InputError("'" + name + "' cannot be a " + what + " in the output folder " + root + ": " + why +
                     "; use letters, digits, '_', '-' or '.'");
  }
  return name;
}

bool LexicallyInside(const std::string& root, const std::string& path) {
  const fs::path relative = fs::path(path).lexically_normal().lexically_relative(fs::path(root).lexically_normal());
  return !relative.empty() && relative != "." && *relative.begin() != "..";
}

}  // namespace xstiff
