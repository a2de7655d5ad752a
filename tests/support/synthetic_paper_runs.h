// Synthetic recordings for the paper-layout figures of every shipped scenario, shared by
// tests/unit/figures/paper_figures_test.cc (layout) and tests/e2e/paper_figures_test.cc (files).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figures/paper_figures.h"
#include "record/recording.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff::test {

// A recording with every column a paper figure reads, each joint oscillating around `offset`
// with amplitude `amplitude` (the awkward cases: tiny spans far from zero, huge values).
inline Recording Synthetic(const std::vector<std::string>& joints, double offset, double amplitude, double phase) {
  std::vector<std::string> columns = {"time", "ee:x", "ee:y", "ee:z", "ee:speed", "E:spring", "vsa:s0"};
  for (const std::string& j : joints) {
    for (const char* prefix : {"q:", "qd:", "theta:", "u:", "E_joint:", "E_cross:"}) columns.push_back(prefix + j);
  }
  for (size_t b = 1; b <= joints.size(); ++b) columns.push_back("E:kin:link" + std::to_string(b));
  Recording r(columns);
  std::vector<double> row(columns.size());
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.005 * k;
    for (size_t c = 0; c < columns.size(); ++c) {
      row[c] = c == 0 ? t : offset + amplitude * std::sin((1 + 0.3 * c) * t + phase);
    }
    r.Append(row.data());
  }
  return r;
}

struct Shipped {
  std::optional<PaperFigureSpec> spec;  // what the file declares (report: figures:)
  ScenarioFile file;
};

// Every shipped scenario (scenarios/*.yaml, in name order) that declares a paper figure.
inline std::vector<Shipped> ShippedFigures() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(SourcePath("scenarios"))) {
    if (e.path().extension() == ".yaml") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Shipped> shipped;
  for (const std::string& path : paths) {
    ScenarioFile file = LoadScenarioFile(path);
    if (std::optional<PaperFigureSpec> spec = PaperFigureFor(file)) shipped.push_back({spec, std::move(file)});
  }
  return shipped;
}

inline RecordingsByRun SyntheticRuns(const Shipped& s, double offset, double amplitude) {
  std::vector<std::string> joints = s.file.variants.front().joints;
  if (joints.empty()) joints = {"joint1", "joint2"};
  RecordingsByRun runs;
  double phase = 0;
  for (const Scenario* run : PaperFigureRuns(*s.spec, s.file)) runs.emplace(run->variant, Synthetic(joints, offset, amplitude, phase += 0.7));
  return runs;
}

}  // namespace xstiff::test
