#include "report/scenario_run.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

#include "record/atomic_file.h"
#include "record/csv_writer.h"
#include "report/provenance.h"
#include "report/sweep_table.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json MetricsJson(const MetricValues& values) {
  Json j = Json::object();
  for (const auto& [name, value] : values) j[name] = value;  // NaN/Inf become null
  return j;
}

Json ChecksJson(const std::vector<ExpectationResult>& checks) {
  Json list = Json::array();
  for (const ExpectationResult& c : checks) {
    Json e;
    e["metric"] = c.expectation.metric;
    if (c.expectation.min) e["min"] = *c.expectation.min;
    if (c.expectation.max) e["max"] = *c.expectation.max;
    e["value"] = c.has_value ? Json(c.value) : Json(nullptr);
    e["pass"] = c.pass;
    e["defined_at"] = c.expectation.location;
    list.push_back(e);
  }
  return list;
}

// Metric names in the order of the first variant's map, then any others.
std::vector<std::string> MetricOrder(const std::vector<VariantOutcome>& outcomes) {
  std::vector<std::string> order;
  std::set<std::string> seen;
  for (const VariantOutcome& o : outcomes) {
    for (const auto& item : o.metrics) {
      if (seen.insert(item.first).second) order.push_back(item.first);
    }
  }
  return order;
}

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

const char* RunStatusText(const RunResult& run) {
  return run.solver_failed ? "solver_failed" : run.diverged ? "diverged" : "ok";
}

bool VariantOutcome::passed() const {
  if (run.diverged) return false;
  for (const ExpectationResult& c : checks) {
    if (!c.pass) return false;
  }
  return true;
}

VariantOutcome RunVariant(const Scenario& s) {
  const auto start = std::chrono::steady_clock::now();
  VariantOutcome o;
  o.scenario = s;
  o.run = RunScenario(s);
  MetricInputs in;
  for (const std::string& column : o.run.recording.columns()) {
    if (column.rfind("q:", 0) == 0) in.joints.push_back(column.substr(2));
  }
  in.omega_nominal = s.metrics.omega_nominal;
  in.skip = s.metrics.skip;
  if (!o.run.diverged) o.metrics = ComputeMetrics(o.run.recording, in);
  for (const auto& [name, value] : o.run.extra_metrics) o.metrics[name] = value;
  o.checks = EvaluateExpectations(s.expect, o.metrics);
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

void WriteVariantOutputs(const std::string& variant_dir, const VariantOutcome& o) {
  const fs::path dir(variant_dir);
  const std::string csv = o.run.diverged ? "timeseries.diverged.csv" : "timeseries.csv";
  // an earlier run's metrics.json (the completion marker, written last) and its time series of
  // the other name go first: if a write below fails (full disk), no marker vouches for a mix of
  // old and new files. Failures to remove are left to the writes, which name the reason.
  std::error_code ignored;
  fs::remove(dir / "metrics.json", ignored);
  fs::remove(dir / (o.run.diverged ? "timeseries.csv" : "timeseries.diverged.csv"), ignored);
  WriteFileAtomic((dir / csv).string(), RecordingCsv(o.run.recording));
  WriteFileAtomic((dir / "scenario.yaml").string(), ResolvedScenarioYaml(o.scenario));

  Json j;
  j["scenario"] = o.scenario.name;
  j["variant"] = o.scenario.variant;
  j["status"] = RunStatusText(o.run);
  j["passed"] = o.passed();
  j["stop_time"] = o.run.stop_time;
  if (o.run.diverged) j["reason"] = o.run.reason;
  j["timeseries"] = csv;
  j["warnings"] = o.run.warnings;
  j["metrics"] = MetricsJson(o.metrics);
  j["expectations"] = ChecksJson(o.checks);
  j["provenance"] = Provenance(o.scenario);
  WriteFileAtomic((dir / "metrics.json").string(), j.dump(2) + "\n");
}

void WriteComparison(const std::string& scenario_dir, const ScenarioFile& file,
                     const std::vector<VariantOutcome>& outcomes) {
  const fs::path dir(scenario_dir);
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
  WriteFileAtomic((dir / "comparison.json").string(), j.dump(2) + "\n");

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
  for (const VariantOutcome& o : outcomes) md << " " << (o.run.diverged ? std::string(RunStatusText(o.run)) + ": " + o.run.reason : "ok") << " |";
  md << "\n";
  for (const std::string& metric : MetricOrder(outcomes)) {
    md << "| " << metric << " |";
    for (const VariantOutcome& o : outcomes) md << " " << Cell(o, metric) << " |";
    md << "\n";
  }
  md << "\n**" << (all_passed ? "All expectations hold." : "Some expectations FAIL.") << "**\n\n";
  md << "Scenario file `" << file.path << "` (hash " << file.hash << "), xstiff " << XSTIFF_VERSION << ", MuJoCo "
     << mj_versionString() << ", " << CpuArchitecture() << ".\n";
  WriteFileAtomic((dir / "comparison.md").string(), md.str());
}

std::string ComparisonTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  std::ostringstream out;
  out << file.name << "\n";
  for (const VariantOutcome& o : outcomes) {
    out << "  " << std::left << std::setw(18) << o.scenario.variant << (o.passed() ? "PASS" : "FAIL");
    if (o.run.solver_failed) out << "  solver failed: " << o.run.reason;
    else if (o.run.diverged) out << "  diverged at t = " << o.run.stop_time << " s: " << o.run.reason;
    out << "  (" << std::fixed << std::setprecision(2) << o.wall_seconds << " s)\n" << std::defaultfloat;
    for (const ExpectationResult& c : o.checks) {
      out << "      " << (c.pass ? "ok   " : "FAIL ") << DescribeBound(c.expectation) << "   value "
          << (c.has_value ? FormatDouble(c.value) : std::string("missing")) << "\n";
    }
  }
  return out.str();
}

}  // namespace xstiff
