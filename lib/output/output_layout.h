// Every path of an output folder, built here and nowhere else:
//   DIR/summary.json, summary.md                  the batch summary (lib/batch)
//   DIR/report.md, report.html                    the reproduction report (lib/report)
//   DIR/<scenario>/                               ScenarioFolder: comparison.json, comparison.md,
//                                                 phase_compare.png, sweep_<metric>.png, compare/,
//                                                 the paper-layout figure figNN_MM.svg/.pdf/.png,
//                                                 picture series figNN_series_<variant>.png
//                                                 and figNN_overlay_<variant>.png
//   DIR/<scenario>/<variant>/                     VariantFolder: timeseries.csv (or
//                                                 timeseries.diverged.csv), metrics.json,
//                                                 scenario.yaml, the figures, frames/, video.mp4,
//                                                 starts/ (a throw's solver starts: part_files.h),
//                                                 complete.json (completion_marker.h), written last
// A variant folder may also stand alone (the folder `xstiff worker --out` is given).
//
// Scenario, variant and metric names become path components. They are checked in one place
// (Component): not empty, not "." or "..", and the joined path must stay inside DIR, read
// lexically; anything else is an InputError. The loader already allows only letters, digits
// and "_.-" in names ("+=" too in sweep run names), at most 200 bytes, none of the names
// above (scenario/folder_names.h), so no valid scenario is refused.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace xstiff {

// One run's folder and the files in it.
class VariantFolder {
 public:
  explicit VariantFolder(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  // "timeseries.csv", or "timeseries.diverged.csv" for a run that diverged (metrics.json
  // names the one written)
  static const char* TimeseriesName(bool diverged);
  std::string Timeseries(bool diverged) const;
  std::string Metrics() const;       // metrics.json: status, metrics, provenance
  std::string CompletionMarker() const;  // complete.json: every file of the run with its hash, written last
  std::string ScenarioYaml() const;  // scenario.yaml: the resolved scenario
  std::string PhasePortrait() const; // phase_portrait.png
  std::string EePath() const;        // ee_path.png
  std::string TimeseriesFigure() const;  // timeseries.png
  std::string Frames() const;        // frames/ (--render)
  std::string Video() const;         // video.mp4 (--video)
  // <part>s/: a run's solved parts (part_files.h; "start": starts/, a throw's solver starts)
  std::string Parts(const std::string& part) const;

 private:
  std::string File(const char* name) const;
  std::string dir_;
};

// One scenario file's folder: what is written after all its runs.
class ScenarioFolder {
 public:
  explicit ScenarioFolder(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  std::string ComparisonJson() const;  // comparison.json
  std::string ComparisonMd() const;    // comparison.md
  std::string PhaseCompare() const;    // phase_compare.png
  std::string SweepPlot(const std::string& metric) const;  // sweep_<metric>.png
  // the paper-layout figure, e.g. fig03_04.svg (stem "fig03_04", extension "svg")
  std::string PaperFigure(const std::string& stem, const std::string& extension) const;
  // a paper picture series (Figs. 7, 11, 13: render/picture_series.h), one strip per variant:
  // fig07_series_<variant>.png
  std::string PictureSeries(int figure, const std::string& variant) const;
  // the same instants overlaid, earlier ones fainter (render/picture_overlay.h):
  // fig07_overlay_<variant>.png
  std::string PictureOverlay(int figure, const std::string& variant) const;
  std::string CompareFrames() const;   // compare/frames/ (layout: compare, --render)
  std::string CompareVideo() const;    // compare/video.mp4

 private:
  std::string dir_;
};

// The --out folder.
class OutputLayout {
 public:
  explicit OutputLayout(std::string root) : root_(std::move(root)) {}
  const std::string& root() const { return root_; }

  ScenarioFolder ScenarioDir(const std::string& scenario) const;                     // DIR/<scenario>
  VariantFolder VariantDir(const std::string& scenario, const std::string& variant) const;  // DIR/<scenario>/<variant>
  VariantFolder VariantDir(const Scenario& s) const { return VariantDir(s.name, s.variant); }
  std::string SummaryJson() const;
  std::string SummaryMd() const;
  std::string ShardJson() const;  // shard.json: which K/N of the run list a --shard batch ran
  std::string ReportMd() const;
  std::string ReportHtml() const;
  std::string ResultsTableMd() const;  // results_table.md: the README's results table (report/results_table.h)

 private:
  std::string root_;
};

// `name` as one path component under `root`, or InputError saying what it names (`what`,
// e.g. "scenario name") and why it cannot: empty, "." or "..", or a path that leads outside root.
const std::string& Component(const std::string& root, const std::string& what, const std::string& name);

// Whether `path` lies strictly inside `root`, compared lexically (no file system access, no
// symlinks followed): "out/a" is inside "out" and "out/", "out/../a" and "/a" are not.
bool LexicallyInside(const std::string& root, const std::string& path);

}  // namespace xstiff
