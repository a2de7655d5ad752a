#include "output/comparison.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>

#include "output/metric_order.h"
#include "output/outcome_json.h"
#include "output/provenance.h"
#include "figures/sweep_table.h"
#include "record/atomic_file.h"
#include "record/csv_writer.h"

namespace xstiff {
namespace {

std::string Cell(const VariantOutcome& o, const std::string& metric) {
  auto it = o.metrics.find(metric);
  if (it == o.metrics.end()) return "—";
  std::ostringstream s;
  s << std::setprecision(4) << it->second;
  for (const ExpectationResult& c : o.checks) {
    if (c.expectation.metric == metric) s << (c.pass ? " ✓" : " ✗") << " (" << DescribeBound(c.expectation) << ")";
  }
  return s.str();
}

// {"axes": [{name, labels}], "metrics": {metric: [{"at": {axis: label}, variant: value}]}}
Json SweepJson(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  Json j;
  for (const SweepAxis& a : file.sweep) j["axes"].push_back({{"name", a.name}, {"labels", a.labels}});
  j["metrics"] = Json::object();
  for (const std::string& metric : SweepMetrics(file, outcomes)) {
    const SweepTable t = MakeSweepTable(file, outcomes, metric);
    Json rows = Json::array();
    for (size_t row = 0; row < t.points.size(); ++row) {
      Json r;
      for (const SweepCoordinate& c : t.points[row]) r["at"][c.axis] = c.label;
      for (size_t col = 0; col < t.variants.size(); ++col) r[t.variants[col]] = t.values[row][col];  // NaN → null
      rows.push_back(r);
    }
    j["metrics"][metric] = rows;
  }
  return j;
}

}  // namespace

void WriteComparison(const ScenarioFolder& folder, const ScenarioFile& file,
                     const std::vector<VariantOutcome>& outcomes) {
  Json j;
  j["scenario"] = file.name;
  bool all_passed = true;
  for (const VariantOutcome& o : outcomes) all_passed = all_passed && o.passed();
  j["passed"] = all_passed;
  Json variants = Json::object();
  for (const VariantOutcome& o : outcomes) {
    Json v;
    v["status"] = RunStatusText(o.run);
    v["passed"] = o.passed();
    v["stiffness"] = o.scenario.stiffness.law;
    v["metrics"] = MetricsJson(o.metrics);
    v["expectations"] = ChecksJson(o.checks);
    variants[o.scenario.variant] = v;
  }
  j["variants"] = variants;
  if (!file.sweep.empty()) j["sweep"] = SweepJson(file, outcomes);
  Json provenance;
  provenance["xstiff_version"] = XSTIFF_VERSION;
  provenance["mujoco_version"] = mj_versionString();
  provenance["cpu_architecture"] = CpuArchitecture();
  provenance["scenario_file"] = file.path;
  provenance["scenario_hash"] = file.hash;
  provenance["resolved_scenarios"] = "see <variant>/scenario.yaml";
  j["provenance"] = provenance;
  WriteFileAtomic(folder.ComparisonJson(), j.dump(2) + "\n");

  std::ostringstream md;
  md << "# " << file.name << "\n\n";
  if (!outcomes.empty() && !outcomes.front().scenario.description.empty()) {
    md << outcomes.front().scenario.description << "\n\n";
  }
  if (!file.sweep.empty()) {
    for (const std::string& metric : SweepMetrics(file, outcomes)) {
      md << SweepTableMarkdown(MakeSweepTable(file, outcomes, metric)) << "\n";
    }
    md << "Every run, with its expectations:\n\n";
  }
  md << "| metric |";
  for (const VariantOutcome& o : outcomes) md << " " << o.scenario.variant << " |";
  md << "\n|---|";
  for (size_t i = 0; i < outcomes.size(); ++i) md << "---|";
  md << "\n| status |";
  for (const VariantOutcome& o : outcomes) md << " " << (HasReason(o.run) ? std::string(RunStatusText(o.run)) + ": " + o.run.reason : "ok") << " |";
  md << "\n";
  std::vector<const VariantOutcome*> listed;
  for (const VariantOutcome& o : outcomes) listed.push_back(&o);
  for (const std::string& metric : MetricDisplayOrder(listed)) {
    md << "| " << metric << " |";
    for (const VariantOutcome& o : outcomes) md << " " << Cell(o, metric) << " |";
    md << "\n";
  }
  md << "\n**" << (all_passed ? "All expectations hold." : "Some expectations FAIL.") << "**\n\n";
  md << "Scenario file `" << file.path << "` (hash " << file.hash << "), xstiff " << XSTIFF_VERSION << ", MuJoCo "
     << mj_versionString() << ", " << CpuArchitecture() << ".\n";
  WriteFileAtomic(folder.ComparisonMd(), md.str());
}

std::string ComparisonTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  std::ostringstream out;
  out << file.name << "\n";
  // the longest variant name and two spaces: "uncoupled_coriolis  PASS", never "...coriolisPASS"
  size_t width = 16;
  for (const VariantOutcome& o : outcomes) width = std::max(width, o.scenario.variant.size());
  for (const VariantOutcome& o : outcomes) {
    out << "  " << std::left << std::setw(static_cast<int>(width + 2)) << o.scenario.variant
        << (o.passed() ? "PASS" : "FAIL");
    if (o.run.ending == RunEnding::kSolverFailed) out << "  solver failed: " << o.run.reason;
    else if (o.run.ending == RunEnding::kDiverged) out << "  diverged at t = " << o.run.stop_time << " s: " << o.run.reason;
    out << "  (" << std::fixed << std::setprecision(2) << o.wall_seconds << " s)\n" << std::defaultfloat;
    for (const std::string& w : o.run.warnings) out << "      warning: " << w << "\n";
    for (const ExpectationResult& c : o.checks) {
      out << "      " << (c.pass ? "ok   " : c.decidable ? "FAIL " : "NOT DECIDABLE ") << DescribeBound(c.expectation) << "   value "
          << (c.has_value ? FormatDouble(c.value) : std::string("missing")) << "\n";
    }
  }
  return out.str();
}

}  // namespace xstiff
